// Generated from openapi/openapi.json by scripts/generate.mjs: do not edit.
// `npm run generate` rewrites it, `npm run check` fails where it is out of date.

import type { EndpointSpec } from "../spec.js";

/** Every POST operation of the service, as its OpenAPI document declares it. */
export const ENDPOINTS = {
  "/v1/quaternions/add": {
    operationId: "add_v1_quaternions_add_post",
    arrays: [
      { name: "a", item: [4], count: "either", flag: false },
      { name: "b", item: [4], count: "either", flag: false },
    ],
    options: ["order"],
    required: ["a", "b"],
    results: [
      { name: "sum", item: [4], count: "either", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/quaternions/conjugate": {
    operationId: "conjugate_v1_quaternions_conjugate_post",
    arrays: [
      { name: "quaternion", item: [4], count: "either", flag: false },
    ],
    options: ["order"],
    required: ["quaternion"],
    results: [
      { name: "conjugate", item: [4], count: "either", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/quaternions/inverse": {
    operationId: "inverse_v1_quaternions_inverse_post",
    arrays: [
      { name: "quaternion", item: [4], count: "either", flag: false },
    ],
    options: ["order"],
    required: ["quaternion"],
    results: [
      { name: "inverse", item: [4], count: "either", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/quaternions/multiply": {
    operationId: "multiply_v1_quaternions_multiply_post",
    arrays: [
      { name: "a", item: [4], count: "either", flag: false },
      { name: "b", item: [4], count: "either", flag: false },
    ],
    options: ["order"],
    required: ["a", "b"],
    results: [
      { name: "product", item: [4], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["a", "b"], query: [] },
        { rows: ["b"], query: ["a"] },
        { rows: ["a"], query: ["b"] },
      ],
      answers: true,
      answer: ["product"],
    },
  },
  "/v1/quaternions/norm": {
    operationId: "norm_v1_quaternions_norm_post",
    arrays: [
      { name: "quaternion", item: [4], count: "either", flag: false },
    ],
    options: ["order"],
    required: ["quaternion"],
    results: [
      { name: "norm", item: [], count: "either", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/quaternions/normalize": {
    operationId: "normalize_v1_quaternions_normalize_post",
    arrays: [
      { name: "quaternion", item: [4], count: "either", flag: false },
    ],
    options: ["order"],
    required: ["quaternion"],
    results: [
      { name: "quaternion", item: [4], count: "either", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/rotations/align-vectors": {
    operationId: "align_vectors_v1_rotations_align_vectors_post",
    arrays: [
      { name: "a", item: [3], count: "either", flag: false },
      { name: "b", item: [3], count: "either", flag: false },
      { name: "weights", item: [], count: "either", flag: false },
    ],
    options: ["order", "primary", "sensitivity"],
    required: ["a", "b"],
    results: [
      { name: "quaternion", item: [4], count: "one", flag: false, optional: false },
      { name: "rssd", item: [], count: "one", flag: false, optional: false },
      { name: "well_defined", item: [], count: "one", flag: true, optional: false },
      { name: "sensitivity", item: [3, 3], count: "one", flag: false, optional: true },
    ],
    npy: {
      forms: [
        { rows: ["a", "b"], query: [] },
      ],
      answers: false,
      answer: ["quaternion", "rssd", "well_defined"],
    },
  },
  "/v1/rotations/angle-between": {
    operationId: "angle_between_v1_rotations_angle_between_post",
    arrays: [
      { name: "a", item: [4], count: "either", flag: false },
      { name: "b", item: [4], count: "either", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["a", "b"],
    results: [
      { name: "angle", item: [], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["a", "b"], query: [] },
      ],
      answers: true,
      answer: ["angle"],
    },
  },
  "/v1/rotations/canonical": {
    operationId: "canonical_v1_rotations_canonical_post",
    arrays: [
      { name: "quaternion", item: [4], count: "either", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["quaternion"],
    results: [
      { name: "quaternion", item: [4], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["quaternion"], query: [] },
      ],
      answers: true,
      answer: ["quaternion"],
    },
  },
  "/v1/rotations/compose": {
    operationId: "compose_v1_rotations_compose_post",
    arrays: [
      { name: "rotations", item: [4], count: "many", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["rotations"],
    results: [
      { name: "quaternion", item: [4], count: "one", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/rotations/from-axis-angle": {
    operationId: "from_axis_angle_v1_rotations_from_axis_angle_post",
    arrays: [
      { name: "axis", item: [3], count: "either", flag: false },
      { name: "angle", item: [], count: "either", flag: false },
    ],
    options: ["order"],
    required: ["axis", "angle"],
    results: [
      { name: "quaternion", item: [4], count: "either", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/rotations/from-davenport": {
    operationId: "from_davenport_v1_rotations_from_davenport_post",
    arrays: [
      { name: "axes", item: [3, 3], count: "either", flag: false },
      { name: "angles", item: [3], count: "either", flag: false },
    ],
    options: ["kind", "degrees", "order"],
    required: ["axes", "kind", "angles"],
    results: [
      { name: "quaternion", item: [4], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["angles"], query: ["axes"] },
        { rows: ["axes", "angles"], query: [] },
      ],
      answers: true,
      answer: ["quaternion"],
    },
  },
  "/v1/rotations/from-euler": {
    operationId: "from_euler_v1_rotations_from_euler_post",
    arrays: [
      { name: "angles", item: [null], count: "either", flag: false },
    ],
    options: ["sequence", "degrees", "order"],
    required: ["sequence", "angles"],
    results: [
      { name: "quaternion", item: [4], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["angles"], query: [] },
      ],
      answers: true,
      answer: ["quaternion"],
    },
  },
  "/v1/rotations/from-matrix": {
    operationId: "from_matrix_v1_rotations_from_matrix_post",
    arrays: [
      { name: "matrix", item: [3, 3], count: "either", flag: false },
    ],
    options: ["order", "orthonormalize"],
    required: ["matrix"],
    results: [
      { name: "quaternion", item: [4], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["matrix"], query: [] },
      ],
      answers: true,
      answer: ["quaternion"],
    },
  },
  "/v1/rotations/from-mrp": {
    operationId: "from_mrp_v1_rotations_from_mrp_post",
    arrays: [
      { name: "mrp", item: [3], count: "either", flag: false },
    ],
    options: ["order"],
    required: ["mrp"],
    results: [
      { name: "quaternion", item: [4], count: "either", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/rotations/from-rotation-vector": {
    operationId: "from_rotation_vector_v1_rotations_from_rotation_vector_post",
    arrays: [
      { name: "rotation_vector", item: [3], count: "either", flag: false },
    ],
    options: ["degrees", "order"],
    required: ["rotation_vector"],
    results: [
      { name: "quaternion", item: [4], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["rotation_vector"], query: [] },
      ],
      answers: true,
      answer: ["quaternion"],
    },
  },
  "/v1/rotations/group": {
    operationId: "group_v1_rotations_group_post",
    arrays: [],
    options: ["group", "axis", "order"],
    required: ["group"],
    results: [
      { name: "quaternion", item: [4], count: "many", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/rotations/interpolate": {
    operationId: "interpolate_v1_rotations_interpolate_post",
    arrays: [
      { name: "times", item: [], count: "either", flag: false },
      { name: "rotations", item: [4], count: "either", flag: false },
      { name: "at", item: [], count: "either", flag: false },
    ],
    options: ["method", "derivatives", "normalize", "order"],
    required: ["times", "rotations", "at", "method"],
    results: [
      { name: "quaternion", item: [4], count: "either", flag: false, optional: false },
      { name: "angular_acceleration", item: [3], count: "either", flag: false, optional: true },
      { name: "angular_velocity", item: [3], count: "either", flag: false, optional: true },
    ],
    npy: null,
  },
  "/v1/rotations/mean": {
    operationId: "mean_v1_rotations_mean_post",
    arrays: [
      { name: "rotations", item: [4], count: "either", flag: false },
      { name: "weights", item: [], count: "either", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["rotations"],
    results: [
      { name: "quaternion", item: [4], count: "one", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["rotations"], query: [] },
      ],
      answers: true,
      answer: ["quaternion"],
    },
  },
  "/v1/rotations/power": {
    operationId: "power_v1_rotations_power_post",
    arrays: [
      { name: "quaternion", item: [4], count: "either", flag: false },
      { name: "exponent", item: [], count: "either", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["quaternion", "exponent"],
    results: [
      { name: "quaternion", item: [4], count: "either", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/rotations/random": {
    operationId: "random_v1_rotations_random_post",
    arrays: [],
    options: ["count", "order", "seed"],
    required: ["count"],
    results: [
      { name: "quaternion", item: [4], count: "many", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/rotations/rotate": {
    operationId: "rotate_v1_rotations_rotate_post",
    arrays: [
      { name: "quaternion", item: [4], count: "either", flag: false },
      { name: "points", item: [3], count: "either", flag: false },
    ],
    options: ["inverse", "normalize", "order"],
    required: ["quaternion", "points"],
    results: [
      { name: "points", item: [3], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["points"], query: ["quaternion"] },
        { rows: ["quaternion", "points"], query: [] },
      ],
      answers: true,
      answer: ["points"],
    },
  },
  "/v1/rotations/slerp": {
    operationId: "slerp_v1_rotations_slerp_post",
    arrays: [
      { name: "start", item: [4], count: "either", flag: false },
      { name: "end", item: [4], count: "either", flag: false },
      { name: "t", item: [], count: "either", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["start", "end", "t"],
    results: [
      { name: "quaternion", item: [4], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["start", "end"], query: ["t"] },
        { rows: ["start", "end", "t"], query: [] },
      ],
      answers: true,
      answer: ["quaternion"],
    },
  },
  "/v1/rotations/to-axis-angle": {
    operationId: "to_axis_angle_v1_rotations_to_axis_angle_post",
    arrays: [
      { name: "quaternion", item: [4], count: "either", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["quaternion"],
    results: [
      { name: "axis", item: [3], count: "either", flag: false, optional: false },
      { name: "angle", item: [], count: "either", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/rotations/to-davenport": {
    operationId: "to_davenport_v1_rotations_to_davenport_post",
    arrays: [
      { name: "quaternion", item: [4], count: "either", flag: false },
      { name: "axes", item: [3, 3], count: "either", flag: false },
    ],
    options: ["kind", "degrees", "normalize", "order"],
    required: ["quaternion", "axes", "kind"],
    results: [
      { name: "angles", item: [3], count: "either", flag: false, optional: false },
      { name: "gimbal_lock", item: [], count: "either", flag: true, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["quaternion"], query: ["axes"] },
        { rows: ["quaternion", "axes"], query: [] },
      ],
      answers: true,
      answer: ["angles", "gimbal_lock"],
    },
  },
  "/v1/rotations/to-euler": {
    operationId: "to_euler_v1_rotations_to_euler_post",
    arrays: [
      { name: "quaternion", item: [4], count: "either", flag: false },
    ],
    options: ["sequence", "degrees", "normalize", "order"],
    required: ["quaternion", "sequence"],
    results: [
      { name: "angles", item: [3], count: "either", flag: false, optional: false },
      { name: "gimbal_lock", item: [], count: "either", flag: true, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["quaternion"], query: [] },
      ],
      answers: true,
      answer: ["angles", "gimbal_lock"],
    },
  },
  "/v1/rotations/to-matrix": {
    operationId: "to_matrix_v1_rotations_to_matrix_post",
    arrays: [
      { name: "quaternion", item: [4], count: "either", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["quaternion"],
    results: [
      { name: "matrix", item: [3, 3], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["quaternion"], query: [] },
      ],
      answers: true,
      answer: ["matrix"],
    },
  },
  "/v1/rotations/to-mrp": {
    operationId: "to_mrp_v1_rotations_to_mrp_post",
    arrays: [
      { name: "quaternion", item: [4], count: "either", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["quaternion"],
    results: [
      { name: "mrp", item: [3], count: "either", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/rotations/to-rotation-vector": {
    operationId: "to_rotation_vector_v1_rotations_to_rotation_vector_post",
    arrays: [
      { name: "quaternion", item: [4], count: "either", flag: false },
    ],
    options: ["degrees", "normalize", "order"],
    required: ["quaternion"],
    results: [
      { name: "rotation_vector", item: [3], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["quaternion"], query: [] },
      ],
      answers: true,
      answer: ["rotation_vector"],
    },
  },
  "/v1/transforms/apply": {
    operationId: "apply_v1_transforms_apply_post",
    arrays: [
      { name: "rotation", item: [4], count: "either", flag: false },
      { name: "translation", item: [3], count: "either", flag: false },
      { name: "points", item: [3], count: "either", flag: false },
    ],
    options: ["inverse", "normalize", "order"],
    required: ["rotation", "translation", "points"],
    results: [
      { name: "points", item: [3], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["points"], query: ["rotation", "translation"] },
        { rows: ["rotation", "translation", "points"], query: [] },
      ],
      answers: true,
      answer: ["points"],
    },
  },
  "/v1/transforms/compose": {
    operationId: "compose_v1_transforms_compose_post",
    arrays: [
      {
        name: "transforms",
        item: [],
        count: "elements",
        flag: false,
        elements: [
          { name: "rotation", item: [4], count: "either", flag: false },
          { name: "translation", item: [3], count: "either", flag: false },
        ],
      },
    ],
    options: ["normalize", "order"],
    required: ["transforms"],
    results: [
      { name: "rotation", item: [4], count: "either", flag: false, optional: false },
      { name: "translation", item: [3], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        {
          rows: ["transforms/0/rotation", "transforms/0/translation", "transforms/1/rotation", "transforms/1/translation"],
          query: [],
        },
      ],
      answers: true,
      answer: ["rotation", "translation"],
    },
  },
  "/v1/transforms/from-dual-quaternion": {
    operationId: "from_dual_quaternion_v1_transforms_from_dual_quaternion_post",
    arrays: [
      { name: "dual_quaternion", item: [8], count: "either", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["dual_quaternion"],
    results: [
      { name: "rotation", item: [4], count: "either", flag: false, optional: false },
      { name: "translation", item: [3], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["dual_quaternion"], query: [] },
      ],
      answers: true,
      answer: ["rotation", "translation"],
    },
  },
  "/v1/transforms/from-exp-coords": {
    operationId: "from_exp_coords_v1_transforms_from_exp_coords_post",
    arrays: [
      { name: "exp_coords", item: [6], count: "either", flag: false },
    ],
    options: ["order"],
    required: ["exp_coords"],
    results: [
      { name: "rotation", item: [4], count: "either", flag: false, optional: false },
      { name: "translation", item: [3], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["exp_coords"], query: [] },
      ],
      answers: true,
      answer: ["rotation", "translation"],
    },
  },
  "/v1/transforms/from-matrix": {
    operationId: "from_matrix_v1_transforms_from_matrix_post",
    arrays: [
      { name: "matrix", item: [4, 4], count: "either", flag: false },
    ],
    options: ["order", "orthonormalize"],
    required: ["matrix"],
    results: [
      { name: "rotation", item: [4], count: "either", flag: false, optional: false },
      { name: "translation", item: [3], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["matrix"], query: [] },
      ],
      answers: true,
      answer: ["rotation", "translation"],
    },
  },
  "/v1/transforms/interpolate": {
    operationId: "interpolate_v1_transforms_interpolate_post",
    arrays: [
      { name: "rotation", item: [4], count: "either", flag: false },
      { name: "translation", item: [3], count: "either", flag: false },
      { name: "times", item: [], count: "either", flag: false },
      { name: "at", item: [], count: "either", flag: false },
    ],
    options: ["method", "normalize", "order"],
    required: ["rotation", "translation", "times", "at", "method"],
    results: [
      { name: "rotation", item: [4], count: "either", flag: false, optional: false },
      { name: "translation", item: [3], count: "either", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/transforms/inverse": {
    operationId: "inverse_v1_transforms_inverse_post",
    arrays: [
      { name: "rotation", item: [4], count: "either", flag: false },
      { name: "translation", item: [3], count: "either", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["rotation", "translation"],
    results: [
      { name: "rotation", item: [4], count: "either", flag: false, optional: false },
      { name: "translation", item: [3], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["rotation", "translation"], query: [] },
      ],
      answers: true,
      answer: ["rotation", "translation"],
    },
  },
  "/v1/transforms/mean": {
    operationId: "mean_v1_transforms_mean_post",
    arrays: [
      { name: "rotation", item: [4], count: "either", flag: false },
      { name: "translation", item: [3], count: "either", flag: false },
      { name: "weights", item: [], count: "either", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["rotation", "translation"],
    results: [
      { name: "rotation", item: [4], count: "either", flag: false, optional: false },
      { name: "translation", item: [3], count: "either", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/transforms/power": {
    operationId: "power_v1_transforms_power_post",
    arrays: [
      { name: "rotation", item: [4], count: "either", flag: false },
      { name: "translation", item: [3], count: "either", flag: false },
      { name: "exponent", item: [], count: "either", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["rotation", "translation", "exponent"],
    results: [
      { name: "rotation", item: [4], count: "either", flag: false, optional: false },
      { name: "translation", item: [3], count: "either", flag: false, optional: false },
    ],
    npy: null,
  },
  "/v1/transforms/to-dual-quaternion": {
    operationId: "to_dual_quaternion_v1_transforms_to_dual_quaternion_post",
    arrays: [
      { name: "rotation", item: [4], count: "either", flag: false },
      { name: "translation", item: [3], count: "either", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["rotation", "translation"],
    results: [
      { name: "dual_quaternion", item: [8], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["rotation", "translation"], query: [] },
      ],
      answers: true,
      answer: ["dual_quaternion"],
    },
  },
  "/v1/transforms/to-exp-coords": {
    operationId: "to_exp_coords_v1_transforms_to_exp_coords_post",
    arrays: [
      { name: "rotation", item: [4], count: "either", flag: false },
      { name: "translation", item: [3], count: "either", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["rotation", "translation"],
    results: [
      { name: "exp_coords", item: [6], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["rotation", "translation"], query: [] },
      ],
      answers: true,
      answer: ["exp_coords"],
    },
  },
  "/v1/transforms/to-matrix": {
    operationId: "to_matrix_v1_transforms_to_matrix_post",
    arrays: [
      { name: "rotation", item: [4], count: "either", flag: false },
      { name: "translation", item: [3], count: "either", flag: false },
    ],
    options: ["normalize", "order"],
    required: ["rotation", "translation"],
    results: [
      { name: "matrix", item: [4, 4], count: "either", flag: false, optional: false },
    ],
    npy: {
      forms: [
        { rows: ["rotation", "translation"], query: [] },
      ],
      answers: true,
      answer: ["matrix"],
    },
  },
} as const satisfies Record<string, EndpointSpec>;

/** The path of every POST operation. */
export type OperationPath = keyof typeof ENDPOINTS;
