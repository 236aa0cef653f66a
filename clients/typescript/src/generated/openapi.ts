// Generated from openapi/openapi.json by scripts/generate.mjs: do not edit.
// `npm run generate` rewrites it, `npm run check` fails where it is out of date.

export interface paths {
    "/health": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Liveness
         * @description 200 while the process serves requests, with the service version and its request limits (VERSOR_MAX_ITEMS, VERSOR_MAX_BODY_BYTES), which clients read to split larger batches. For a liveness probe: it checks nothing else, so a busy server is not restarted. HEAD answers the same status and headers without the body.
         */
        get: operations["health_health_get"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        /**
         * Liveness
         * @description 200 while the process serves requests, with the service version and its request limits (VERSOR_MAX_ITEMS, VERSOR_MAX_BODY_BYTES), which clients read to split larger batches. For a liveness probe: it checks nothing else, so a busy server is not restarted. HEAD answers the same status and headers without the body.
         */
        head: operations["health_health_head"];
        patch?: never;
        trace?: never;
    };
    "/metrics": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Prometheus metrics
         * @description Request counts by route and status, a latency histogram, items processed and validation failures by kind, in Prometheus' text format, summed over all workers. HEAD answers the same status and headers without the body.
         */
        get: operations["metrics_metrics_get"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        /**
         * Prometheus metrics
         * @description Request counts by route and status, a latency histogram, items processed and validation failures by kind, in Prometheus' text format, summed over all workers. HEAD answers the same status and headers without the body.
         */
        head: operations["metrics_metrics_head"];
        patch?: never;
        trace?: never;
    };
    "/ready": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Readiness
         * @description 200 once the app has started and checked its numerical core, 503 while it starts or shuts down. For a readiness probe: traffic goes elsewhere meanwhile. HEAD answers the same status and headers without the body.
         */
        get: operations["ready_ready_get"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        /**
         * Readiness
         * @description 200 once the app has started and checked its numerical core, 503 while it starts or shuts down. For a readiness probe: traffic goes elsewhere meanwhile. HEAD answers the same status and headers without the body.
         */
        head: operations["ready_ready_head"];
        patch?: never;
        trace?: never;
    };
    "/v1/quaternions/add": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Component-wise sum a + b
         * @description The sum of two quaternions, component by component. Each field takes one quaternion or a list of them; two lists pair up element-wise and a single quaternion pairs with every item of the other field.
         */
        post: operations["add_v1_quaternions_add_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/quaternions/conjugate": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Conjugate q̄
         * @description (w, −x, −y, −z) of one quaternion or each of a list.
         */
        post: operations["conjugate_v1_quaternions_conjugate_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/quaternions/inverse": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Inverse q⁻¹ = q̄ / ‖q‖²
         * @description The multiplicative inverse, so that q·q⁻¹ = 1. A zero quaternion has none (422), nor has one whose inverse is beyond the float64 range.
         */
        post: operations["inverse_v1_quaternions_inverse_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/quaternions/multiply": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Hamilton product a·b
         * @description The Hamilton product of any finite quaternions (not only unit ones): (w1, v1)·(w2, v2) = (w1 w2 − v1·v2, w1 v2 + w2 v1 + v1 × v2). Not commutative. Each field takes one quaternion or a list of them; two lists pair up element-wise and a single quaternion pairs with every item of the other field.
         */
        post: operations["multiply_v1_quaternions_multiply_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/quaternions/norm": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Euclidean norm ‖q‖
         * @description The Euclidean norm √(w² + x² + y² + z²) (not its square), correct to a few ulps at every finite magnitude. A norm beyond the float64 range is a 422.
         */
        post: operations["norm_v1_quaternions_norm_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/quaternions/normalize": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Unit quaternion q / ‖q‖
         * @description The unit quaternion in the direction of q, correct to a few ulps at every finite magnitude, subnormal included. A zero quaternion is a 422.
         */
        post: operations["normalize_v1_quaternions_normalize_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/align-vectors": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * The rotation best aligning two sets of vectors
         * @description The rotation C minimizing ½ Σ wᵢ ‖aᵢ − C bᵢ‖² (Wahba's problem, solved by Kabsch's SVD method as SciPy's Rotation.align_vectors(a, b)), and rssd = sqrt(Σ wᵢ ‖aᵢ − C bᵢ‖²). a and b hold the same number of non-zero vectors (not necessarily unit); weights (default all 1) are ≥ 0 and not all 0. With "primary": true the first pair is aligned exactly (SciPy's infinite weight; its own weight and residual are not used) and the others as well as that allows; one pair gives the smallest rotation taking b to a. well_defined is false where C is not unique: one pair, all vectors parallel, or no pair off the primary axis. "sensitivity": true adds SciPy's sensitivity matrix (the covariance of the rotation vector error, for unit-variance noise), defined only for a unique answer without a primary pair. A .npy body is equally weighted (weights are taken in JSON only); the answer is JSON.
         */
        post: operations["align_vectors_v1_rotations_align_vectors_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/angle-between": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Angle between rotations
         * @description The angle in [0, π] of the rotation a⁻¹·b taking a to b: 2·atan2(‖v‖, |w|) of (w, v) = ā·b, exact for rotations 1e-12 rad apart and at π. Symmetric, and the same for q and −q. a and b pair up like NumPy broadcasting. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["angle_between_v1_rotations_angle_between_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/canonical": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * The canonical sign of a unit quaternion
         * @description q or −q (the same rotation), whichever has w > 0, or, where w = 0, the first non-zero of x, y, z positive: the sign from-matrix returns. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["canonical_v1_rotations_canonical_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/compose": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * One rotation equal to a sequence of rotations
         * @description The rotation equal to applying the listed rotations in order: [q1, q2, q3] gives q3·q2·q1, since R_q2 R_q1 = R_(q2·q1). Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["compose_v1_rotations_compose_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/from-axis-angle": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Unit quaternion of a rotation about an axis
         * @description (cos(a/2), sin(a/2)·axis/‖axis‖): the right-handed rotation by the angle a, in radians, about the axis, which may be any non-zero vector. Axes and angles pair up like the fields of the other endpoints.
         */
        post: operations["from_axis_angle_v1_rotations_from_axis_angle_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/from-davenport": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Unit quaternion of angles about three axes
         * @description The rotation by three angles about three axes (Davenport angles). The three axes may be any non-zero vectors (they are normalized), the middle one orthogonal to the first and to the third (|cos| at most 1e-7); kind extrinsic rotates about the fixed axes in order (R = R_3 R_2 R_1), intrinsic about the moving body's (R = R_1 R_2 R_3). With the basis axes this is the Euler case. Angles are radians, or degrees with "degrees": true. axes is one triple for every item or one per item (SciPy's broadcasting), pairing with the other field like NumPy broadcasting.
         */
        post: operations["from_davenport_v1_rotations_from_davenport_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/from-euler": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Unit quaternion of Euler angles
         * @description The rotation by the angles about the axes of the sequence, one angle per letter. The sequence is 1 to 3 of the letters x, y, z (extrinsic: about the fixed axes, applied in the written order) or of X, Y, Z (intrinsic: about the moving body's axes), no letter repeated consecutively: "xyz" with [a, b, c] is R_z(c) R_y(b) R_x(a), "XYZ" is R_X(a) R_Y(b) R_Z(c). Angles are radians, or degrees with "degrees": true.
         */
        post: operations["from_euler_v1_rotations_from_euler_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/from-matrix": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Unit quaternion of a rotation matrix
         * @description The canonical unit quaternion of a rotation matrix: w ≥ 0, and where w = 0 the first non-zero of x, y, z is positive. The matrix must be orthonormal (max |RᵀR − I| within the matrix tolerance, default 1e-6) with det > 0, or send "orthonormalize": true to use the nearest rotation of any non-singular matrix with det > 0. Exact to rounding at and near 180°.
         */
        post: operations["from_matrix_v1_rotations_from_matrix_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/from-mrp": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Unit quaternion of modified Rodrigues parameters
         * @description ((1 − ‖p‖²), 2p) / (1 + ‖p‖²): the rotation by 4·atan(‖p‖) about p, for any finite p. An MRP with ‖p‖ > 1 is read as its shadow −p/‖p‖² (the same rotation), so the quaternion always has w ≥ 0.
         */
        post: operations["from_mrp_v1_rotations_from_mrp_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/from-rotation-vector": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Unit quaternion of a rotation vector
         * @description (cos(θ/2), sin(θ/2)·v/θ), θ = ‖v‖: the rotation by the angle θ about the direction of v (exponential coordinates). Exact for tiny angles (a Taylor series below 1e-3 rad); the zero vector is the identity. A vector whose norm is beyond the float64 range is a 422. ‖v‖ is in radians, or degrees with "degrees": true.
         */
        post: operations["from_rotation_vector_v1_rotations_from_rotation_vector_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/group": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * The rotations of a point group
         * @description The rotations of a finite rotation group (SciPy's Rotation.create_group), canonical, each once: I (icosahedral, 60), O (octahedral, 24), T (tetrahedral, 12), Cn (cyclic, n) or Dn (dihedral, 2n), n a positive integer. Cn is the turns by 2πk/n about axis (x, y or z; default z), k = 0, ..., n − 1; Dn is Cn then the n half turns about the axes normal to it at angles πk/n from the next axis (y for x, z for y, x for z). I, O and T take no axis and are in descending order of [w, x, y, z], the identity first.
         */
        post: operations["group_v1_rotations_group_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/interpolate": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Interpolate rotations between keyframes
         * @description The rotations at the times `at` of a path through keyframe rotations at strictly increasing `times` (at least 2). "slerp": piecewise slerp at constant angular velocity per segment, as SciPy's Slerp (a time equal to an inner keyframe's ends the segment before it). "cubic": the C² spline of SciPy's RotationSpline, whose angular velocity and acceleration are continuous. Every `at` must be within [times[0], times[-1]]. With `derivatives` 1 the answer also holds the angular velocity, with 2 also the angular acceleration: in the rotating (body) frame, in rad per unit of time (squared), as RotationSpline gives them (for slerp: constant per segment, acceleration 0). Where the cubic spline's rates do not settle (keyframes that turn towards a half turn in little time), the answer is a 422, not an unsettled path. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["interpolate_v1_rotations_interpolate_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/mean": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Mean of rotations
         * @description The weighted chordal L2 mean: the rotation R minimizing Σ wᵢ ‖R − Rᵢ‖² (Frobenius), by Markley's method, the eigenvector of the largest eigenvalue of Σ wᵢ qᵢ qᵢᵀ (SciPy's Rotation.mean); canonical sign, the same for any sign of each input. Weights (default all 1) are one per rotation, ≥ 0 and not all 0. Where the largest eigenvalue is repeated (e.g. two rotations a half turn apart, equally weighted) the mean is not unique and one of the means is returned. A .npy body is equally weighted (weights are taken in JSON only); its answer is one quaternion, of shape (4,). Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["mean_v1_rotations_mean_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/power": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * A rotation to a power
         * @description q^p: the rotation by p times the angle of q about the same axis (SciPy's Rotation.__pow__): p = 2 is q·q, p = 0.5 the half-way rotation, p = −1 the inverse; 0, 1 and −1 are exact. The angle of q is taken in [0, π] (q with w ≥ 0), so fractional powers follow the shorter way round. quaternion and exponent pair up like NumPy broadcasting. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["power_v1_rotations_power_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/random": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Uniformly random rotations
         * @description count rotations drawn uniformly (Haar measure) from all rotations, with the canonical sign. The generator is NumPy's default_rng(seed) (PCG64): standard_normal((count, 4)) read as [x, y, z, w] rows, normalized, as SciPy's Rotation.random(count, rng=default_rng(seed)); so a seed (an integer in [0, 2^53 − 1]) gives the same rotations on every version, and no seed fresh ones. count is at most VERSOR_MAX_ITEMS. Answers in .npy under Accept: application/x-npy.
         */
        post: operations["random_v1_rotations_random_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/rotate": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Rotate points by unit quaternions
         * @description q·(0, p)·q̄ for each pair of quaternion and point: one quaternion with many points, many with one, or two lists of equal length pairing up. With "inverse": true, by the inverse rotation: q̄·(0, p)·q (SciPy's apply(p, inverse=True)). Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["rotate_v1_rotations_rotate_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/slerp": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Spherical linear interpolation between two rotations
         * @description The rotation at fraction t ∈ [0, 1] of the shortest arc from start to end, at constant angular velocity: (sin((1 − t)Ω)·start + sin(tΩ)·end) / sin Ω, end taken with the sign nearer start, Ω = 2·atan2(‖start − end‖, ‖start + end‖). t = 0 gives start and t = 1 end (or −end, the same rotation) exactly; below Ω = 1e-8 the weights are 1 − t and t, so start = end is no 0/0. start, end and t pair up like NumPy broadcasting (equal lengths, or one item). Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["slerp_v1_rotations_slerp_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/to-axis-angle": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Axis and angle of a unit quaternion
         * @description The unit axis and the angle in [0, π] radians of the rotation, the angle computed as 2·atan2(‖v‖, |w|) so that tiny angles are exact. The identity gives angle 0 and the axis [1, 0, 0]. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["to_axis_angle_v1_rotations_to_axis_angle_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/to-davenport": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Angles about three axes of a unit quaternion
         * @description Three angles about three axes (Davenport angles) that give the rotation, as SciPy's as_davenport: the Euler method generalised by the angle λ between the first and third axes (the second angle's range is shifted by λ). The three axes may be any non-zero vectors (they are normalized), the middle one orthogonal to the first and to the third (|cos| at most 1e-7); kind extrinsic rotates about the fixed axes in order (R = R_3 R_2 R_1), intrinsic about the moving body's (R = R_1 R_2 R_3). With the basis axes this is the Euler case. Ranges: first and third angles in [−π, π], the second in [0, π] for proper Euler sequences (first axis = third) and in [−π/2, π/2] for Tait-Bryan ones when the axes are the basis. Where the second angle is within 1e-12 rad of its limit (gimbal lock), the third angle is 0, the first carries the whole rotation, and that item's gimbal_lock is true. The angles always give back the rotation to 1e-12. Angles are radians, or degrees with "degrees": true. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized. axes is one triple for every item or one per item (SciPy's broadcasting), pairing with the other field like NumPy broadcasting.
         */
        post: operations["to_davenport_v1_rotations_to_davenport_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/to-euler": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Euler angles of a unit quaternion
         * @description Angles about the axes of a 3-letter sequence that give the rotation, as SciPy's as_euler. The sequence is 1 to 3 of the letters x, y, z (extrinsic: about the fixed axes, applied in the written order) or of X, Y, Z (intrinsic: about the moving body's axes), no letter repeated consecutively: "xyz" with [a, b, c] is R_z(c) R_y(b) R_x(a), "XYZ" is R_X(a) R_Y(b) R_Z(c). Ranges: first and third angles in [−π, π], the second in [0, π] for proper Euler sequences (first axis = third) and in [−π/2, π/2] for Tait-Bryan ones. Where the second angle is within 1e-12 rad of its limit (gimbal lock), the third angle is 0, the first carries the whole rotation, and that item's gimbal_lock is true. The angles always give back the rotation to 1e-12. Angles are radians, or degrees with "degrees": true. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["to_euler_v1_rotations_to_euler_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/to-matrix": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Rotation matrix of a unit quaternion
         * @description The lecture's rotation matrix R_q, row-major, acting on column vectors (p' = R p). q and −q give the same matrix. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["to_matrix_v1_rotations_to_matrix_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/to-mrp": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Modified Rodrigues parameters of a unit quaternion
         * @description p = v / (1 + w) for q read with the canonical sign (w ≥ 0), so ‖p‖ ≤ 1: tan(θ/4) times the unit axis (SciPy's choice). Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["to_mrp_v1_rotations_to_mrp_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/rotations/to-rotation-vector": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Rotation vector of a unit quaternion
         * @description The unit axis times the angle in [0, π], 2·atan2(‖v‖, |w|), read with the canonical sign (w > 0, or at a half turn the first non-zero of x, y, z positive), so q and −q give the same vector. Exact for tiny angles and at π; in degrees with "degrees": true. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["to_rotation_vector_v1_rotations_to_rotation_vector_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/transforms/apply": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Apply rigid transforms to points
         * @description R p + t for each pair of transform and point (SciPy's RigidTransform.apply): one transform with many points, many with one, or lists of equal length pairing up; with "inverse": true, R⁻¹ (p − t). A .npy body is (N, 3) points with ?rotation=w,x,y,z&translation=x,y,z (one transform for every point), or (N, 10) rows of a transform then a point. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["apply_v1_transforms_apply_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/transforms/compose": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * One rigid transform equal to a sequence of transforms
         * @description The transform equal to applying the listed transforms in order: [T1, T2, T3] gives T3 ∘ T2 ∘ T1 (SciPy's T3 * T2 * T1), T2 ∘ T1 = (q2·q1, R2 t1 + t2). Each element is {rotation, translation}, its fields one item or a list; the elements pair up like NumPy broadcasting (equal lengths, or one item), and the answer is one transform where every field of every element was one. At least one element. A .npy body is (N, 14), each row T1 then T2. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["compose_v1_transforms_compose_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/transforms/from-dual-quaternion": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Rigid transform of a unit dual quaternion
         * @description The transforms of dual quaternions real + ε dual, 8 numbers: the real part, then the dual part, each a quaternion in order (SciPy's RigidTransform.from_dual_quat). The rotation is the real part (its sign kept), the translation 2 (dual·real̄)'s vector part. Without "normalize", each must be unit: the real part's norm within the unit tolerance of 1, and the dual part orthogonal to it, |real·dual| / (‖real‖ ‖dual‖) (the cosine of the angle between the parts) within the unit tolerance of 0: a rule relative to the dual part, so that it holds alike at every scale of translation. With "normalize": true, any dual quaternion is normalized first as SciPy's normalize_dual_quaternion does: a zero real part is the identity rotation; else the real part is divided by its norm, the dual part by the same norm and made orthogonal to the real one. The unit tolerance is VERSOR_UNIT_TOLERANCE (default 1e-6).
         */
        post: operations["from_dual_quaternion_v1_transforms_from_dual_quaternion_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/transforms/from-exp-coords": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Rigid transform of exponential coordinates
         * @description exp(ω, ρ) for six numbers: the rotation vector ω (radians), then the translational part ρ of the twist (SciPy's RigidTransform.from_exp_coords): the rotation exp ω and the translation V(ω) ρ, V(ω) x = x + (1 − cos θ)/θ a × x + (1 − sin θ/θ) a × (a × x), θ = ‖ω‖, a = ω/θ. Exact for tiny and zero rotations (a Taylor series below θ = 0.001). Coordinates whose rotation or translation is beyond the float64 range are a 422.
         */
        post: operations["from_exp_coords_v1_transforms_from_exp_coords_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/transforms/from-matrix": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Rigid transform of a homogeneous matrix
         * @description The rotation and translation of 4×4 matrices [[R, t], [0, 0, 0, 1]]. The last row must be exactly [0, 0, 0, 1]; the 3×3 block R is read as /v1/rotations/from-matrix reads a matrix: orthonormal (max |RᵀR − I| within the matrix tolerance, default 1e-6) with det > 0, or with "orthonormalize": true its nearest rotation; the quaternion has the canonical sign. t is the last column.
         */
        post: operations["from_matrix_v1_transforms_from_matrix_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/transforms/interpolate": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Interpolate rigid transforms between keyframes
         * @description The transforms at the times `at` of a path through keyframe transforms at strictly increasing `times` (at least 2), which pair with rotation and translation like NumPy broadcasting (one item is the same for every time). "screw": along the constant screw motion between consecutive keyframes, T_i ∘ (T_i⁻¹ T_{i+1})^s with s the fraction of the segment (ScLERP); "decoupled": the rotation slerped and the translation interpolated linearly. Both rotations are /v1/rotations/interpolate's slerp (the short way, antipodal keyframe quaternions included; a time equal to an inner keyframe's ends the segment before it); a pure rotation moves along the slerp, a pure translation along the straight line, and a keyframe's time gives the keyframe exactly. Every `at` must be within [times[0], times[-1]]. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["interpolate_v1_transforms_interpolate_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/transforms/inverse": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Inverse of a rigid transform
         * @description T⁻¹ = (q̄, −R⁻¹ t), which maps p to R⁻¹ (p − t) (SciPy's RigidTransform.inv). A transform is two fields, rotation (unit quaternions) and translation ([x, y, z]), mapping p to R_q p + t (the rotation first); each takes one item or a list, and they pair up like NumPy broadcasting. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["inverse_v1_transforms_inverse_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/transforms/mean": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Mean of rigid transforms
         * @description One transform (SciPy's RigidTransform.mean): the rotations' weighted chordal L2 mean, as /v1/rotations/mean (canonical sign), and the translations' weighted mean Σ wᵢ tᵢ / Σ wᵢ. Weights (default all 1) are one per transform, ≥ 0 and not all 0; rotation and translation pair up like NumPy broadcasting, at least one transform. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["mean_v1_transforms_mean_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/transforms/power": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * A rigid transform to a power
         * @description T^p, the twist of T scaled by p (SciPy's RigidTransform.__pow__): exp(p·log T). p = 2 is T ∘ T, p = 0.5 the transform whose square is T, p = 0 the identity, p = −1 the inverse (0, 1 and −1 exactly). The rotation part is /v1/rotations/power's of the same rotation and exponent (its angle taken in [0, π], the same branch at π). The transforms and exponents pair up like NumPy broadcasting. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["power_v1_transforms_power_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/transforms/to-dual-quaternion": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Unit dual quaternion of a rigid transform
         * @description real + ε dual with real = q (its sign kept) and dual = ½ (0, t)·q, as 8 numbers: the real part, then the dual part, each a quaternion in order (SciPy's RigidTransform.as_dual_quat, up to the sign of both). A transform is two fields, rotation (unit quaternions) and translation ([x, y, z]), mapping p to R_q p + t (the rotation first); each takes one item or a list, and they pair up like NumPy broadcasting. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["to_dual_quaternion_v1_transforms_to_dual_quaternion_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/transforms/to-exp-coords": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Exponential coordinates of a rigid transform
         * @description The twist (ω, V(ω)⁻¹ t) of transforms (SciPy's RigidTransform.as_exp_coords), the inverse of from-exp-coords: ω the rotation vector, its angle in [0, π] (q read with the canonical sign), then V(ω)⁻¹ t = t − (θ/2) a × t + (1 − (θ/2) cot(θ/2)) a × (a × t). Exact for tiny angles and stable at π. A transform is two fields, rotation (unit quaternions) and translation ([x, y, z]), mapping p to R_q p + t (the rotation first); each takes one item or a list, and they pair up like NumPy broadcasting. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["to_exp_coords_v1_transforms_to_exp_coords_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/v1/transforms/to-matrix": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Homogeneous matrix of a rigid transform
         * @description The 4×4 matrix [[R, t], [0, 0, 0, 1]], row-major, acting on column vectors (SciPy's RigidTransform.as_matrix); R is /v1/rotations/to-matrix's, entry for entry. A transform is two fields, rotation (unit quaternions) and translation ([x, y, z]), mapping p to R_q p + t (the rotation first); each takes one item or a list, and they pair up like NumPy broadcasting. Quaternions must have |‖q‖ − 1| within the unit tolerance (default 1e-6), or send "normalize": true to have any non-zero quaternion normalized.
         */
        post: operations["to_matrix_v1_transforms_to_matrix_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
}
export type webhooks = Record<string, never>;
export interface components {
    schemas: {
        /** AlignVectorsRequest */
        AlignVectorsRequest: {
            /**
             * A
             * @description The vectors a_i, in the frame C rotates into.
             */
            a: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
            /**
             * B
             * @description The vectors b_i, one per a_i, which C rotates.
             */
            b: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /**
             * Primary
             * @description Align the first pair exactly, the others as well as that allows.
             * @default false
             */
            primary?: boolean;
            /**
             * Sensitivity
             * @description Also return SciPy's 3×3 sensitivity matrix of the answer.
             * @default false
             */
            sensitivity?: boolean;
            /**
             * Weights
             * @description Non-negative weights, one per item, not all zero (default: all 1).
             */
            weights?: (number | number[]) | null;
        };
        /** AlignVectorsResponse */
        AlignVectorsResponse: {
            /**
             * Quaternion
             * @description [w, x, y, z] (or [x, y, z, w] with order 'xyzw').
             * @example [
             *       0.7071067811865476,
             *       0,
             *       0,
             *       0.7071067811865476
             *     ]
             */
            quaternion: [
                number,
                number,
                number,
                number
            ];
            /** Rssd */
            rssd: number;
            /** Sensitivity */
            sensitivity?: [
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][]
            ] | null;
            /** Well Defined */
            well_defined: boolean;
        };
        /** AngleBetweenRequest */
        AngleBetweenRequest: {
            /** A */
            a: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /** B */
            b: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
        };
        /** AngleResponse */
        AngleResponse: {
            /** Angle */
            angle: number | number[];
        };
        /** AnglesResponse */
        AnglesResponse: {
            /** Angles */
            angles: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
            /** Gimbal Lock */
            gimbal_lock: boolean | boolean[];
        };
        /** ApplyRequest */
        ApplyRequest: {
            /**
             * Inverse
             * @description Apply the inverse transforms, R⁻¹ (p − t), instead.
             * @default false
             */
            inverse?: boolean;
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /**
             * Points
             * @description The points they move.
             */
            points: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
            /**
             * Rotation
             * @description The rotations R_q of the transforms (unit quaternions), applied first.
             */
            rotation: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /**
             * Translation
             * @description The translations t, applied after the rotation: p ↦ R_q p + t.
             */
            translation: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
        };
        /** AxisAngleInput */
        AxisAngleInput: {
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /** Quaternion */
            quaternion: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
        };
        /** AxisAngleResponse */
        AxisAngleResponse: {
            /** Angle */
            angle: number | number[];
            /** Axis */
            axis: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
        };
        /** ComposeRequest */
        ComposeRequest: {
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /**
             * Rotations
             * @description Rotations in the order they are applied; at least one.
             */
            rotations: [
                number,
                number,
                number,
                number
            ][];
        };
        /** ComposeResponse */
        ComposeResponse: {
            /**
             * Quaternion
             * @description [w, x, y, z] (or [x, y, z, w] with order 'xyzw').
             * @example [
             *       0.7071067811865476,
             *       0,
             *       0,
             *       0.7071067811865476
             *     ]
             */
            quaternion: [
                number,
                number,
                number,
                number
            ];
        };
        /** ComposeTransformsRequest */
        ComposeTransformsRequest: {
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /**
             * Transforms
             * @description Transforms in the order they are applied, at least one; each element's fields take one item or a list, and the elements pair up like NumPy broadcasting.
             */
            transforms: components["schemas"]["TransformParts"][];
        };
        /** ConjugateResponse */
        ConjugateResponse: {
            /** Conjugate */
            conjugate: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
        };
        /** DualQuaternionResponse */
        DualQuaternionResponse: {
            /** Dual Quaternion */
            dual_quaternion: [
                number,
                number,
                number,
                number,
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number,
                number,
                number,
                number,
                number
            ][];
        };
        /**
         * ErrorItem
         * @description One thing wrong with the request: where (a body pointer or a query parameter) and what.
         */
        ErrorItem: {
            /**
             * Message
             * @example norm 1.5 is not within 1e-06 of 1
             */
            message: string;
            /**
             * Parameter
             * @description The offending query parameter, where the error is not in the body.
             * @default null
             * @example quaternion
             */
            parameter?: string | null;
            /**
             * Pointer
             * @description RFC 6901 JSON pointer to the offending item in the request body ('' for the body as a whole). For a .npy body, /7 is row 7 of the array.
             * @default null
             * @example /quaternion/7
             */
            pointer?: string | null;
        };
        /** ExpCoordsResponse */
        ExpCoordsResponse: {
            /** Exp Coords */
            exp_coords: [
                number,
                number,
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number,
                number,
                number
            ][];
        };
        /** FromAxisAngleRequest */
        FromAxisAngleRequest: {
            /** Angle */
            angle: number | number[];
            /** Axis */
            axis: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
        };
        /** FromDavenportRequest */
        FromDavenportRequest: {
            /** Angles */
            angles: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
            /**
             * Axes
             * @description One triple of axes for every item, or one triple per item.
             */
            axes: [
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][]
            ] | [
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][]
            ][];
            /**
             * Degrees
             * @description Every angle of the request and of the answer is in degrees, not radians.
             * @default false
             */
            degrees?: boolean;
            /**
             * Kind
             * @description extrinsic (or SciPy's e): about the fixed axes, applied in order; intrinsic (or i): about the axes of the moving body.
             * @enum {string}
             */
            kind: "extrinsic" | "intrinsic" | "e" | "i";
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
        };
        /** FromDualQuaternionRequest */
        FromDualQuaternionRequest: {
            /** Dual Quaternion */
            dual_quaternion: [
                number,
                number,
                number,
                number,
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number,
                number,
                number,
                number,
                number
            ][];
            /**
             * Normalize
             * @description Normalize each dual quaternion first (SciPy's normalize_dual_quaternion) instead of rejecting one that is not unit to the tolerance: a zero real part is the identity rotation.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
        };
        /** FromEulerRequest */
        FromEulerRequest: {
            /** Angles */
            angles: ([
            ] | [
                number
            ] | [
                number,
                number
            ]) | ([
            ] | [
                number
            ] | [
                number,
                number
            ])[];
            /**
             * Degrees
             * @description Every angle of the request and of the answer is in degrees, not radians.
             * @default false
             */
            degrees?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /**
             * Sequence
             * @description 1 to 3 letters. Axes of the rotations in the order they are applied: lowercase (xyz) is extrinsic, about the fixed frame's axes; uppercase (XYZ) is intrinsic, about the moving body's axes. No letter may repeat consecutively.
             * @example xyz
             */
            sequence: string;
        };
        /** FromExpCoordsRequest */
        FromExpCoordsRequest: {
            /** Exp Coords */
            exp_coords: [
                number,
                number,
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number,
                number,
                number
            ][];
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
        };
        /** FromMatrixRequest */
        FromMatrixRequest: {
            /** Matrix */
            matrix: [
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][]
            ] | [
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][]
            ][];
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /**
             * Orthonormalize
             * @description Replace each matrix by its nearest rotation (the orthogonal polar factor) first, instead of rejecting one that is not orthonormal to the tolerance.
             * @default false
             */
            orthonormalize?: boolean;
        };
        /** FromMrpRequest */
        FromMrpRequest: {
            /** Mrp */
            mrp: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
        };
        /** FromRotationVectorRequest */
        FromRotationVectorRequest: {
            /**
             * Degrees
             * @description Every angle of the request and of the answer is in degrees, not radians.
             * @default false
             */
            degrees?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /** Rotation Vector */
            rotation_vector: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
        };
        /** GroupRequest */
        GroupRequest: {
            /**
             * Axis
             * @description The main axis of Cn and Dn (default z; SciPy's upper case X, Y, Z too); not taken for I, O, T.
             */
            axis?: ("x" | "y" | "z" | "X" | "Y" | "Z") | null;
            /**
             * Group
             * @description I (60 rotations), O (24), T (12), Cn (n) or Dn (2n), n a positive integer, e.g. D6.
             * @example D6
             */
            group: string;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
        };
        /** HealthResponse */
        HealthResponse: {
            limits: components["schemas"]["Limits"];
            /**
             * Status
             * @constant
             */
            status: "ok";
            /** Version */
            version: string;
        };
        /** HomogeneousMatrixResponse */
        HomogeneousMatrixResponse: {
            /** Matrix */
            matrix: [
                [
                    number,
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number,
                    number
                ][]
            ] | [
                [
                    number,
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number,
                    number
                ][]
            ][];
        };
        /** InterpolateRequest */
        InterpolateRequest: {
            /**
             * At
             * @description Times within [times[0], times[-1]] to evaluate at.
             */
            at: number | number[];
            /**
             * Derivatives
             * @description 0: rotations only; 1: and angular velocities; 2: and accelerations.
             * @default 0
             */
            derivatives?: number;
            /**
             * Method
             * @description slerp: piecewise (SciPy's Slerp); cubic: C² (SciPy's RotationSpline).
             * @enum {string}
             */
            method: "slerp" | "cubic";
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /**
             * Rotations
             * @description One rotation per keyframe time.
             */
            rotations: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /**
             * Times
             * @description Keyframe times, strictly increasing, at least 2.
             */
            times: number | number[];
        };
        /** InterpolateResponse */
        InterpolateResponse: {
            /** Angular Acceleration */
            angular_acceleration?: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][] | null;
            /** Angular Velocity */
            angular_velocity?: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][] | null;
            /** Quaternion */
            quaternion: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
        };
        /** InverseResponse */
        InverseResponse: {
            /** Inverse */
            inverse: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
        };
        /**
         * Limits
         * @description The request limits of this server, so that a client can split larger batches.
         */
        Limits: {
            /**
             * Max Body Bytes
             * @description Largest accepted request body, in bytes.
             */
            max_body_bytes: number;
            /**
             * Max Items
             * @description Most items one field of one request may hold.
             */
            max_items: number;
        };
        /** MatrixResponse */
        MatrixResponse: {
            /** Matrix */
            matrix: [
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][]
            ] | [
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][]
            ][];
        };
        /** MeanRequest */
        MeanRequest: {
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /** Rotations */
            rotations: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /**
             * Weights
             * @description Non-negative weights, one per item, not all zero (default: all 1).
             */
            weights?: (number | number[]) | null;
        };
        /** MrpResponse */
        MrpResponse: {
            /** Mrp */
            mrp: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
        };
        /** NormResponse */
        NormResponse: {
            /** Norm */
            norm: number | number[];
        };
        /** OneQuaternionResponse */
        OneQuaternionResponse: {
            /**
             * Quaternion
             * @description [w, x, y, z] (or [x, y, z, w] with order 'xyzw').
             * @example [
             *       0.7071067811865476,
             *       0,
             *       0,
             *       0.7071067811865476
             *     ]
             */
            quaternion: [
                number,
                number,
                number,
                number
            ];
        };
        /** PointsResponse */
        PointsResponse: {
            /** Points */
            points: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
        };
        /** PowerRequest */
        PowerRequest: {
            /** Exponent */
            exponent: number | number[];
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /** Quaternion */
            quaternion: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
        };
        /**
         * Problem
         * @description An RFC 9457 problem document.
         */
        Problem: {
            /**
             * Detail
             * @description What went wrong with this request.
             */
            detail: string;
            /**
             * Error Count
             * @description How many errors there were in all.
             */
            error_count: number;
            /**
             * Errors
             * @description The individual errors, at most 50.
             */
            errors: components["schemas"]["ErrorItem"][];
            /**
             * Status
             * @description The HTTP status code.
             */
            status: number;
            /**
             * Title
             * @description Short summary of the kind of problem.
             */
            title: string;
            /**
             * Type
             * @description URI identifying the kind of problem.
             * @example urn:versor:problem:invalid
             */
            type: string;
        };
        /** ProductResponse */
        ProductResponse: {
            /** Product */
            product: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
        };
        /** QuaternionInput */
        QuaternionInput: {
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /** Quaternion */
            quaternion: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
        };
        /** QuaternionListResponse */
        QuaternionListResponse: {
            /** Quaternion */
            quaternion: [
                number,
                number,
                number,
                number
            ][];
        };
        /** QuaternionPair */
        QuaternionPair: {
            /**
             * A
             * @description The left factors (or the first terms).
             */
            a: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /**
             * B
             * @description The right factors (or the second terms).
             */
            b: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
        };
        /** QuaternionResponse */
        QuaternionResponse: {
            /** Quaternion */
            quaternion: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
        };
        /** RandomRequest */
        RandomRequest: {
            /**
             * Count
             * @description How many; at most VERSOR_MAX_ITEMS (default 1 000 000).
             */
            count: number;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /** Seed */
            seed?: number | null;
        };
        /** ReadyResponse */
        ReadyResponse: {
            /**
             * Status
             * @constant
             */
            status: "ready";
        };
        /** RotateRequest */
        RotateRequest: {
            /**
             * Inverse
             * @description Rotate by the inverse rotation R⁻¹ (q̄·(0, p)·q) instead.
             * @default false
             */
            inverse?: boolean;
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /**
             * Points
             * @description The points they rotate.
             */
            points: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
            /**
             * Quaternion
             * @description The rotations.
             */
            quaternion: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
        };
        /** RotationVectorResponse */
        RotationVectorResponse: {
            /** Rotation Vector */
            rotation_vector: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
        };
        /** SlerpRequest */
        SlerpRequest: {
            /**
             * End
             * @description Where each path ends.
             */
            end: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /**
             * Start
             * @description Where each path starts.
             */
            start: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /**
             * T
             * @description The fraction of the way from start to end, in [0, 1],
             */
            t: number | number[];
        };
        /** SumResponse */
        SumResponse: {
            /** Sum */
            sum: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
        };
        /** ToDavenportRequest */
        ToDavenportRequest: {
            /**
             * Axes
             * @description One triple of axes for every item, or one triple per item.
             */
            axes: [
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][]
            ] | [
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number
                ][]
            ][];
            /**
             * Degrees
             * @description Every angle of the request and of the answer is in degrees, not radians.
             * @default false
             */
            degrees?: boolean;
            /**
             * Kind
             * @description extrinsic (or SciPy's e): about the fixed axes, applied in order; intrinsic (or i): about the axes of the moving body.
             * @enum {string}
             */
            kind: "extrinsic" | "intrinsic" | "e" | "i";
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /** Quaternion */
            quaternion: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
        };
        /** ToEulerRequest */
        ToEulerRequest: {
            /**
             * Degrees
             * @description Every angle of the request and of the answer is in degrees, not radians.
             * @default false
             */
            degrees?: boolean;
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /** Quaternion */
            quaternion: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /**
             * Sequence
             * @description 3 letters. Axes of the rotations in the order they are applied: lowercase (xyz) is extrinsic, about the fixed frame's axes; uppercase (XYZ) is intrinsic, about the moving body's axes. No letter may repeat consecutively.
             * @example ZYX
             */
            sequence: string;
        };
        /** ToRotationVectorRequest */
        ToRotationVectorRequest: {
            /**
             * Degrees
             * @description Every angle of the request and of the answer is in degrees, not radians.
             * @default false
             */
            degrees?: boolean;
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /** Quaternion */
            quaternion: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
        };
        /** TransformFromMatrixRequest */
        TransformFromMatrixRequest: {
            /** Matrix */
            matrix: [
                [
                    number,
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number,
                    number
                ][]
            ] | [
                [
                    number,
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number,
                    number
                ][],
                [
                    number,
                    number,
                    number,
                    number
                ][]
            ][];
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /**
             * Orthonormalize
             * @description Replace each matrix by its nearest rotation (the orthogonal polar factor) first, instead of rejecting one that is not orthonormal to the tolerance.
             * @default false
             */
            orthonormalize?: boolean;
        };
        /** TransformInterpolateRequest */
        TransformInterpolateRequest: {
            /**
             * At
             * @description Times within [times[0], times[-1]] to evaluate at.
             */
            at: number | number[];
            /**
             * Method
             * @description screw: along the constant screw motion between keyframes (ScLERP); decoupled: slerp of the rotation, linear interpolation of the translation.
             * @enum {string}
             */
            method: "screw" | "decoupled";
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /**
             * Rotation
             * @description The rotations R_q of the transforms (unit quaternions), applied first.
             */
            rotation: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /**
             * Times
             * @description Keyframe times, strictly increasing, at least 2.
             */
            times: number | number[];
            /**
             * Translation
             * @description The translations t, applied after the rotation: p ↦ R_q p + t.
             */
            translation: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
        };
        /** TransformMeanRequest */
        TransformMeanRequest: {
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /**
             * Rotation
             * @description The rotations R_q of the transforms (unit quaternions), applied first.
             */
            rotation: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /**
             * Translation
             * @description The translations t, applied after the rotation: p ↦ R_q p + t.
             */
            translation: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
            /**
             * Weights
             * @description Non-negative weights, one per item, not all zero (default: all 1).
             */
            weights?: (number | number[]) | null;
        };
        /**
         * TransformParts
         * @description A transform: its rotation and translation, one-or-many each, pairing like NumPy.
         */
        TransformParts: {
            /**
             * Rotation
             * @description The rotations R_q of the transforms (unit quaternions), applied first.
             */
            rotation: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /**
             * Translation
             * @description The translations t, applied after the rotation: p ↦ R_q p + t.
             */
            translation: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
        };
        /** TransformPowerRequest */
        TransformPowerRequest: {
            /** Exponent */
            exponent: number | number[];
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /**
             * Rotation
             * @description The rotations R_q of the transforms (unit quaternions), applied first.
             */
            rotation: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /**
             * Translation
             * @description The translations t, applied after the rotation: p ↦ R_q p + t.
             */
            translation: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
        };
        /** TransformRequest */
        TransformRequest: {
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /**
             * Rotation
             * @description The rotations R_q of the transforms (unit quaternions), applied first.
             */
            rotation: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /**
             * Translation
             * @description The translations t, applied after the rotation: p ↦ R_q p + t.
             */
            translation: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
        };
        /** TransformResponse */
        TransformResponse: {
            /** Rotation */
            rotation: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
            /** Translation */
            translation: [
                number,
                number,
                number
            ] | [
                number,
                number,
                number
            ][];
        };
        /** UnitQuaternionInput */
        UnitQuaternionInput: {
            /**
             * Normalize
             * @description Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1.
             * @default false
             */
            normalize?: boolean;
            /**
             * Order
             * @description Component order of every quaternion in the request and the response.
             * @default wxyz
             * @enum {string}
             */
            order?: "wxyz" | "xyzw";
            /** Quaternion */
            quaternion: [
                number,
                number,
                number,
                number
            ] | [
                number,
                number,
                number,
                number
            ][];
        };
    };
    responses: never;
    parameters: never;
    requestBodies: never;
    headers: never;
    pathItems: never;
}
export type $defs = Record<string, never>;
export interface operations {
    health_health_get: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "limits": {
                     *         "max_body_bytes": 67108864,
                     *         "max_items": 1000000
                     *       },
                     *       "status": "ok",
                     *       "version": "0.1.0"
                     *     }
                     */
                    "application/json": components["schemas"]["HealthResponse"];
                };
            };
        };
    };
    health_health_head: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "limits": {
                     *         "max_body_bytes": 67108864,
                     *         "max_items": 1000000
                     *       },
                     *       "status": "ok",
                     *       "version": "0.1.0"
                     *     }
                     */
                    "application/json": components["schemas"]["HealthResponse"];
                };
            };
        };
    };
    metrics_metrics_get: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "text/plain; version=1.0.0; charset=utf-8": string;
                };
            };
        };
    };
    metrics_metrics_head: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "text/plain; version=1.0.0; charset=utf-8": string;
                };
            };
        };
    };
    ready_ready_get: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "status": "ready"
                     *     }
                     */
                    "application/json": components["schemas"]["ReadyResponse"];
                };
            };
            /** @description Not ready */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    ready_ready_head: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "status": "ready"
                     *     }
                     */
                    "application/json": components["schemas"]["ReadyResponse"];
                };
            };
            /** @description Not ready */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    add_v1_quaternions_add_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "a": [
                 *         1,
                 *         2,
                 *         3,
                 *         4
                 *       ],
                 *       "b": [
                 *         [
                 *           0.5,
                 *           0,
                 *           0,
                 *           0
                 *         ],
                 *         [
                 *           0,
                 *           0,
                 *           0,
                 *           -4
                 *         ]
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["QuaternionPair"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "sum": [
                     *         [
                     *           1.5,
                     *           2,
                     *           3,
                     *           4
                     *         ],
                     *         [
                     *           1,
                     *           2,
                     *           3,
                     *           0
                     *         ]
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["SumResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    conjugate_v1_quaternions_conjugate_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "quaternion": [
                 *         1,
                 *         2,
                 *         3,
                 *         4
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["QuaternionInput"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "conjugate": [
                     *         1,
                     *         -2,
                     *         -3,
                     *         -4
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["ConjugateResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    inverse_v1_quaternions_inverse_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "quaternion": [
                 *         0,
                 *         0,
                 *         2,
                 *         0
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["QuaternionInput"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "inverse": [
                     *         0,
                     *         0,
                     *         -0.5,
                     *         0
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["InverseResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    multiply_v1_quaternions_multiply_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. With an (N, 4) body, 4 comma-separated numbers: The left factors (or the first terms). for every row. */
                a?: string;
                /** @description Only with an application/x-npy body. With an (N, 4) body, 4 comma-separated numbers: The right factors (or the second terms). for every row. */
                b?: string;
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "a": [
                 *         0,
                 *         1,
                 *         0,
                 *         0
                 *       ],
                 *       "b": [
                 *         0,
                 *         0,
                 *         1,
                 *         0
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["QuaternionPair"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "product": [
                     *         0,
                     *         0,
                     *         0,
                     *         1
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["ProductResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    norm_v1_quaternions_norm_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "quaternion": [
                 *         [
                 *           1,
                 *           2,
                 *           3,
                 *           4
                 *         ],
                 *         [
                 *           0,
                 *           3,
                 *           0,
                 *           4
                 *         ]
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["QuaternionInput"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "norm": [
                     *         5.477225575051661,
                     *         5
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["NormResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    normalize_v1_quaternions_normalize_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "quaternion": [
                 *         0,
                 *         3,
                 *         0,
                 *         4
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["QuaternionInput"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "quaternion": [
                     *         0,
                     *         0.6,
                     *         0,
                     *         0.8
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["QuaternionResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    align_vectors_v1_rotations_align_vectors_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Align the first pair exactly, the others as well as that allows. */
                primary?: string;
                /** @description Only with an application/x-npy body. Also return SciPy's 3×3 sensitivity matrix of the answer. */
                sensitivity?: string;
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "a": [
                 *         [
                 *           0,
                 *           1,
                 *           0
                 *         ],
                 *         [
                 *           -1,
                 *           0,
                 *           0
                 *         ]
                 *       ],
                 *       "b": [
                 *         [
                 *           1,
                 *           0,
                 *           0
                 *         ],
                 *         [
                 *           0,
                 *           1,
                 *           0
                 *         ]
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["AlignVectorsRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "quaternion": [
                     *         0.7071067811865475,
                     *         0,
                     *         0,
                     *         0.7071067811865475
                     *       ],
                     *       "rssd": 0,
                     *       "well_defined": true
                     *     }
                     */
                    "application/json": components["schemas"]["AlignVectorsResponse"];
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    angle_between_v1_rotations_angle_between_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
                /** @description Only with an application/x-npy body. Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1. */
                normalize?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "a": [
                 *         1,
                 *         0,
                 *         0,
                 *         0
                 *       ],
                 *       "b": [
                 *         [
                 *           0.7071067811865476,
                 *           0,
                 *           0,
                 *           0.7071067811865476
                 *         ],
                 *         [
                 *           0,
                 *           1,
                 *           0,
                 *           0
                 *         ]
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["AngleBetweenRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "angle": [
                     *         1.5707963267948966,
                     *         3.141592653589793
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["AngleResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    canonical_v1_rotations_canonical_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
                /** @description Only with an application/x-npy body. Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1. */
                normalize?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "quaternion": [
                 *         [
                 *           -0.7071067811865476,
                 *           0,
                 *           0,
                 *           0.7071067811865476
                 *         ],
                 *         [
                 *           0,
                 *           0,
                 *           -1,
                 *           0
                 *         ]
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["UnitQuaternionInput"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "quaternion": [
                     *         [
                     *           0.7071067811865476,
                     *           0,
                     *           0,
                     *           -0.7071067811865476
                     *         ],
                     *         [
                     *           0,
                     *           0,
                     *           1,
                     *           0
                     *         ]
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["QuaternionResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    compose_v1_rotations_compose_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "rotations": [
                 *         [
                 *           0.7071067811865476,
                 *           0.7071067811865476,
                 *           0,
                 *           0
                 *         ],
                 *         [
                 *           0.7071067811865476,
                 *           0,
                 *           0,
                 *           0.7071067811865476
                 *         ]
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["ComposeRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "quaternion": [
                     *         0.5,
                     *         0.5,
                     *         0.5,
                     *         0.5
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["ComposeResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    from_axis_angle_v1_rotations_from_axis_angle_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "angle": 1.5707963267948966,
                 *       "axis": [
                 *         0,
                 *         0,
                 *         2
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["FromAxisAngleRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "quaternion": [
                     *         0.7071067811865476,
                     *         0,
                     *         0,
                     *         0.7071067811865475
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["QuaternionResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    from_davenport_v1_rotations_from_davenport_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. With an (N, 3) body, 9 comma-separated numbers: One triple of axes for every item, or one triple per item. for every row. */
                axes?: string;
                /** @description Only with an application/x-npy body. Required. extrinsic (or SciPy's e): about the fixed axes, applied in order; intrinsic (or i): about the axes of the moving body. */
                kind?: string;
                /** @description Only with an application/x-npy body. Every angle of the request and of the answer is in degrees, not radians. */
                degrees?: string;
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "angles": [
                 *         90,
                 *         90,
                 *         0
                 *       ],
                 *       "axes": [
                 *         [
                 *           0,
                 *           0,
                 *           1
                 *         ],
                 *         [
                 *           1,
                 *           0,
                 *           0
                 *         ],
                 *         [
                 *           0,
                 *           0,
                 *           1
                 *         ]
                 *       ],
                 *       "degrees": true,
                 *       "kind": "intrinsic"
                 *     }
                 */
                "application/json": components["schemas"]["FromDavenportRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "quaternion": [
                     *         0.5000000000000001,
                     *         0.5,
                     *         0.4999999999999999,
                     *         0.5
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["QuaternionResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    from_euler_v1_rotations_from_euler_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Required. 1 to 3 letters. Axes of the rotations in the order they are applied: lowercase (xyz) is extrinsic, about the fixed frame's axes; uppercase (XYZ) is intrinsic, about the moving body's axes. No letter may repeat consecutively. */
                sequence?: string;
                /** @description Only with an application/x-npy body. Every angle of the request and of the answer is in degrees, not radians. */
                degrees?: string;
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "angles": [
                 *         0,
                 *         0,
                 *         90
                 *       ],
                 *       "degrees": true,
                 *       "sequence": "xyz"
                 *     }
                 */
                "application/json": components["schemas"]["FromEulerRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "quaternion": [
                     *         0.7071067811865476,
                     *         0,
                     *         0,
                     *         0.7071067811865475
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["QuaternionResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    from_matrix_v1_rotations_from_matrix_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Replace each matrix by its nearest rotation (the orthogonal polar factor) first, instead of rejecting one that is not orthonormal to the tolerance. */
                orthonormalize?: string;
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "matrix": [
                 *         [
                 *           0,
                 *           -1,
                 *           0
                 *         ],
                 *         [
                 *           1,
                 *           0,
                 *           0
                 *         ],
                 *         [
                 *           0,
                 *           0,
                 *           1
                 *         ]
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["FromMatrixRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "quaternion": [
                     *         0.7071067811865475,
                     *         0,
                     *         0,
                     *         0.7071067811865475
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["QuaternionResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    from_mrp_v1_rotations_from_mrp_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "mrp": [
                 *         0,
                 *         0,
                 *         0.41421356237309503
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["FromMrpRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "quaternion": [
                     *         0.7071067811865475,
                     *         0,
                     *         0,
                     *         0.7071067811865475
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["QuaternionResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    from_rotation_vector_v1_rotations_from_rotation_vector_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Every angle of the request and of the answer is in degrees, not radians. */
                degrees?: string;
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "rotation_vector": [
                 *         0,
                 *         0,
                 *         1.5707963267948966
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["FromRotationVectorRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "quaternion": [
                     *         0.7071067811865476,
                     *         0,
                     *         0,
                     *         0.7071067811865475
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["QuaternionResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    group_v1_rotations_group_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "group": "D2"
                 *     }
                 */
                "application/json": components["schemas"]["GroupRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "quaternion": [
                     *         [
                     *           1,
                     *           0,
                     *           0,
                     *           0
                     *         ],
                     *         [
                     *           0,
                     *           0,
                     *           0,
                     *           1
                     *         ],
                     *         [
                     *           0,
                     *           1,
                     *           0,
                     *           0
                     *         ],
                     *         [
                     *           0,
                     *           0,
                     *           1,
                     *           0
                     *         ]
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["QuaternionListResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    interpolate_v1_rotations_interpolate_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "at": [
                 *         0.5,
                 *         1.5
                 *       ],
                 *       "derivatives": 1,
                 *       "method": "slerp",
                 *       "rotations": [
                 *         [
                 *           1,
                 *           0,
                 *           0,
                 *           0
                 *         ],
                 *         [
                 *           0.7071067811865476,
                 *           0,
                 *           0,
                 *           0.7071067811865476
                 *         ],
                 *         [
                 *           0,
                 *           0,
                 *           0,
                 *           1
                 *         ]
                 *       ],
                 *       "times": [
                 *         0,
                 *         1,
                 *         2
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["InterpolateRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "angular_velocity": [
                     *         [
                     *           0,
                     *           0,
                     *           1.5707963267948966
                     *         ],
                     *         [
                     *           0,
                     *           0,
                     *           1.5707963267948966
                     *         ]
                     *       ],
                     *       "quaternion": [
                     *         [
                     *           0.9238795325112867,
                     *           0,
                     *           0,
                     *           0.3826834323650898
                     *         ],
                     *         [
                     *           0.3826834323650898,
                     *           0,
                     *           0,
                     *           0.9238795325112867
                     *         ]
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["InterpolateResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    mean_v1_rotations_mean_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
                /** @description Only with an application/x-npy body. Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1. */
                normalize?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "rotations": [
                 *         [
                 *           1,
                 *           0,
                 *           0,
                 *           0
                 *         ],
                 *         [
                 *           0.7071067811865476,
                 *           0,
                 *           0,
                 *           0.7071067811865476
                 *         ]
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["MeanRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "quaternion": [
                     *         0.9238795325112867,
                     *         0,
                     *         0,
                     *         0.38268343236508984
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["OneQuaternionResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    power_v1_rotations_power_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "exponent": [
                 *         2,
                 *         0.5
                 *       ],
                 *       "quaternion": [
                 *         0.7071067811865476,
                 *         0,
                 *         0,
                 *         0.7071067811865476
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["PowerRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "quaternion": [
                     *         [
                     *           6.123233995736766e-17,
                     *           0,
                     *           0,
                     *           1
                     *         ],
                     *         [
                     *           0.9238795325112867,
                     *           0,
                     *           0,
                     *           0.3826834323650898
                     *         ]
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["QuaternionResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    random_v1_rotations_random_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "count": 2,
                 *       "seed": 42
                 *     }
                 */
                "application/json": components["schemas"]["RandomRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "quaternion": [
                     *         [
                     *           0.5808325393650813,
                     *           0.18817375576319426,
                     *           -0.6422275881713418,
                     *           0.4634306030554158
                     *         ],
                     *         [
                     *           0.1334159522093214,
                     *           0.8230998094189101,
                     *           0.5493615441488346,
                     *           -0.0539331182210158
                     *         ]
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["QuaternionListResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    rotate_v1_rotations_rotate_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. With an (N, 3) body, 4 comma-separated numbers: The rotations. for every row. */
                quaternion?: string;
                /** @description Only with an application/x-npy body. Rotate by the inverse rotation R⁻¹ (q̄·(0, p)·q) instead. */
                inverse?: string;
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
                /** @description Only with an application/x-npy body. Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1. */
                normalize?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "points": [
                 *         [
                 *           1,
                 *           0,
                 *           0
                 *         ],
                 *         [
                 *           0,
                 *           2,
                 *           0
                 *         ]
                 *       ],
                 *       "quaternion": [
                 *         0.7071067811865476,
                 *         0,
                 *         0,
                 *         0.7071067811865476
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["RotateRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "points": [
                     *         [
                     *           0,
                     *           1,
                     *           0
                     *         ],
                     *         [
                     *           -2,
                     *           0,
                     *           0
                     *         ]
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["PointsResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    slerp_v1_rotations_slerp_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. With an (N, 8) body, a number: The fraction of the way from start to end, in [0, 1], for every row. */
                t?: string;
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
                /** @description Only with an application/x-npy body. Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1. */
                normalize?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "end": [
                 *         0,
                 *         0,
                 *         0,
                 *         1
                 *       ],
                 *       "start": [
                 *         1,
                 *         0,
                 *         0,
                 *         0
                 *       ],
                 *       "t": [
                 *         0,
                 *         0.5,
                 *         1
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["SlerpRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "quaternion": [
                     *         [
                     *           1,
                     *           0,
                     *           0,
                     *           0
                     *         ],
                     *         [
                     *           0.7071067811865475,
                     *           0,
                     *           0,
                     *           0.7071067811865475
                     *         ],
                     *         [
                     *           0,
                     *           0,
                     *           0,
                     *           1
                     *         ]
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["QuaternionResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    to_axis_angle_v1_rotations_to_axis_angle_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "quaternion": [
                 *         0.7071067811865476,
                 *         0,
                 *         0,
                 *         -0.7071067811865476
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["AxisAngleInput"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "angle": 1.5707963267948966,
                     *       "axis": [
                     *         0,
                     *         0,
                     *         -1
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["AxisAngleResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    to_davenport_v1_rotations_to_davenport_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. With an (N, 4) body, 9 comma-separated numbers: One triple of axes for every item, or one triple per item. for every row. */
                axes?: string;
                /** @description Only with an application/x-npy body. Required. extrinsic (or SciPy's e): about the fixed axes, applied in order; intrinsic (or i): about the axes of the moving body. */
                kind?: string;
                /** @description Only with an application/x-npy body. Every angle of the request and of the answer is in degrees, not radians. */
                degrees?: string;
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
                /** @description Only with an application/x-npy body. Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1. */
                normalize?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "axes": [
                 *         [
                 *           0,
                 *           0,
                 *           1
                 *         ],
                 *         [
                 *           1,
                 *           0,
                 *           0
                 *         ],
                 *         [
                 *           0,
                 *           0,
                 *           1
                 *         ]
                 *       ],
                 *       "degrees": true,
                 *       "kind": "intrinsic",
                 *       "quaternion": [
                 *         0.5,
                 *         0.5,
                 *         0.5,
                 *         0.5
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["ToDavenportRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "angles": [
                     *         90,
                     *         90,
                     *         0
                     *       ],
                     *       "gimbal_lock": false
                     *     }
                     */
                    "application/json": components["schemas"]["AnglesResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    to_euler_v1_rotations_to_euler_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Required. 3 letters. Axes of the rotations in the order they are applied: lowercase (xyz) is extrinsic, about the fixed frame's axes; uppercase (XYZ) is intrinsic, about the moving body's axes. No letter may repeat consecutively. */
                sequence?: string;
                /** @description Only with an application/x-npy body. Every angle of the request and of the answer is in degrees, not radians. */
                degrees?: string;
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
                /** @description Only with an application/x-npy body. Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1. */
                normalize?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "degrees": true,
                 *       "quaternion": [
                 *         [
                 *           0.7071067811865476,
                 *           0,
                 *           0,
                 *           0.7071067811865476
                 *         ],
                 *         [
                 *           0.7071067811865476,
                 *           0,
                 *           0.7071067811865476,
                 *           0
                 *         ]
                 *       ],
                 *       "sequence": "ZYX"
                 *     }
                 */
                "application/json": components["schemas"]["ToEulerRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "angles": [
                     *         [
                     *           90,
                     *           0,
                     *           0
                     *         ],
                     *         [
                     *           0,
                     *           90,
                     *           0
                     *         ]
                     *       ],
                     *       "gimbal_lock": [
                     *         false,
                     *         true
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["AnglesResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    to_matrix_v1_rotations_to_matrix_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
                /** @description Only with an application/x-npy body. Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1. */
                normalize?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "quaternion": [
                 *         0.7071067811865476,
                 *         0,
                 *         0,
                 *         0.7071067811865476
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["UnitQuaternionInput"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "matrix": [
                     *         [
                     *           0,
                     *           -1,
                     *           0
                     *         ],
                     *         [
                     *           1,
                     *           0,
                     *           0
                     *         ],
                     *         [
                     *           0,
                     *           0,
                     *           1
                     *         ]
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["MatrixResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    to_mrp_v1_rotations_to_mrp_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "quaternion": [
                 *         0.7071067811865476,
                 *         0,
                 *         0,
                 *         0.7071067811865476
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["UnitQuaternionInput"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "mrp": [
                     *         0,
                     *         0,
                     *         0.4142135623730951
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["MrpResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    to_rotation_vector_v1_rotations_to_rotation_vector_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Every angle of the request and of the answer is in degrees, not radians. */
                degrees?: string;
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
                /** @description Only with an application/x-npy body. Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1. */
                normalize?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "quaternion": [
                 *         0.7071067811865476,
                 *         0,
                 *         0,
                 *         0.7071067811865476
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["ToRotationVectorRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "rotation_vector": [
                     *         0,
                     *         0,
                     *         1.5707963267948966
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["RotationVectorResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    apply_v1_transforms_apply_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. With an (N, 3) body, 4 comma-separated numbers: The rotations R_q of the transforms (unit quaternions), applied first. for every row. */
                rotation?: string;
                /** @description Only with an application/x-npy body. With an (N, 3) body, 3 comma-separated numbers: The translations t, applied after the rotation: p ↦ R_q p + t. for every row. */
                translation?: string;
                /** @description Only with an application/x-npy body. Apply the inverse transforms, R⁻¹ (p − t), instead. */
                inverse?: string;
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
                /** @description Only with an application/x-npy body. Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1. */
                normalize?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "points": [
                 *         [
                 *           1,
                 *           0,
                 *           0
                 *         ],
                 *         [
                 *           0,
                 *           1,
                 *           0
                 *         ]
                 *       ],
                 *       "rotation": [
                 *         0.7071067811865476,
                 *         0,
                 *         0,
                 *         0.7071067811865476
                 *       ],
                 *       "translation": [
                 *         1,
                 *         2,
                 *         3
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["ApplyRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "points": [
                     *         [
                     *           1,
                     *           3,
                     *           3
                     *         ],
                     *         [
                     *           0,
                     *           2,
                     *           3
                     *         ]
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["PointsResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    compose_v1_transforms_compose_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
                /** @description Only with an application/x-npy body. Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1. */
                normalize?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "transforms": [
                 *         {
                 *           "rotation": [
                 *             0.7071067811865476,
                 *             0,
                 *             0,
                 *             0.7071067811865476
                 *           ],
                 *           "translation": [
                 *             1,
                 *             0,
                 *             0
                 *           ]
                 *         },
                 *         {
                 *           "rotation": [
                 *             1,
                 *             0,
                 *             0,
                 *             0
                 *           ],
                 *           "translation": [
                 *             [
                 *               0,
                 *               0,
                 *               1
                 *             ],
                 *             [
                 *               0,
                 *               0,
                 *               2
                 *             ]
                 *           ]
                 *         }
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["ComposeTransformsRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "rotation": [
                     *         [
                     *           0.7071067811865476,
                     *           0,
                     *           0,
                     *           0.7071067811865476
                     *         ],
                     *         [
                     *           0.7071067811865476,
                     *           0,
                     *           0,
                     *           0.7071067811865476
                     *         ]
                     *       ],
                     *       "translation": [
                     *         [
                     *           1,
                     *           0,
                     *           1
                     *         ],
                     *         [
                     *           1,
                     *           0,
                     *           2
                     *         ]
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["TransformResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    from_dual_quaternion_v1_transforms_from_dual_quaternion_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Normalize each dual quaternion first (SciPy's normalize_dual_quaternion) instead of rejecting one that is not unit to the tolerance: a zero real part is the identity rotation. */
                normalize?: string;
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "dual_quaternion": [
                 *         0.5,
                 *         0.5,
                 *         0.5,
                 *         0.5,
                 *         -1.5,
                 *         0,
                 *         1,
                 *         0.5
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["FromDualQuaternionRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "rotation": [
                     *         0.5,
                     *         0.5,
                     *         0.5,
                     *         0.5
                     *       ],
                     *       "translation": [
                     *         1,
                     *         2,
                     *         3
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["TransformResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    from_exp_coords_v1_transforms_from_exp_coords_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "exp_coords": [
                 *         0,
                 *         0,
                 *         1.5707963267948966,
                 *         1,
                 *         0,
                 *         0
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["FromExpCoordsRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "rotation": [
                     *         0.7071067811865476,
                     *         0,
                     *         0,
                     *         0.7071067811865475
                     *       ],
                     *       "translation": [
                     *         0.6366197723675814,
                     *         0.6366197723675813,
                     *         0
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["TransformResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    from_matrix_v1_transforms_from_matrix_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Replace each matrix by its nearest rotation (the orthogonal polar factor) first, instead of rejecting one that is not orthonormal to the tolerance. */
                orthonormalize?: string;
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "matrix": [
                 *         [
                 *           0,
                 *           -1,
                 *           0,
                 *           1
                 *         ],
                 *         [
                 *           1,
                 *           0,
                 *           0,
                 *           2
                 *         ],
                 *         [
                 *           0,
                 *           0,
                 *           1,
                 *           3
                 *         ],
                 *         [
                 *           0,
                 *           0,
                 *           0,
                 *           1
                 *         ]
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["TransformFromMatrixRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "rotation": [
                     *         0.7071067811865475,
                     *         0,
                     *         0,
                     *         0.7071067811865475
                     *       ],
                     *       "translation": [
                     *         1,
                     *         2,
                     *         3
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["TransformResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    interpolate_v1_transforms_interpolate_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "at": [
                 *         0,
                 *         0.5,
                 *         1
                 *       ],
                 *       "method": "screw",
                 *       "rotation": [
                 *         [
                 *           1,
                 *           0,
                 *           0,
                 *           0
                 *         ],
                 *         [
                 *           0,
                 *           0,
                 *           0,
                 *           1
                 *         ]
                 *       ],
                 *       "times": [
                 *         0,
                 *         1
                 *       ],
                 *       "translation": [
                 *         [
                 *           0,
                 *           0,
                 *           0
                 *         ],
                 *         [
                 *           2,
                 *           0,
                 *           0
                 *         ]
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["TransformInterpolateRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "rotation": [
                     *         [
                     *           1,
                     *           0,
                     *           0,
                     *           0
                     *         ],
                     *         [
                     *           0.7071067811865476,
                     *           0,
                     *           0,
                     *           0.7071067811865475
                     *         ],
                     *         [
                     *           0,
                     *           0,
                     *           0,
                     *           1
                     *         ]
                     *       ],
                     *       "translation": [
                     *         [
                     *           0,
                     *           0,
                     *           0
                     *         ],
                     *         [
                     *           1,
                     *           -1,
                     *           0
                     *         ],
                     *         [
                     *           2,
                     *           0,
                     *           0
                     *         ]
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["TransformResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    inverse_v1_transforms_inverse_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
                /** @description Only with an application/x-npy body. Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1. */
                normalize?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "rotation": [
                 *         0.7071067811865476,
                 *         0,
                 *         0,
                 *         0.7071067811865476
                 *       ],
                 *       "translation": [
                 *         1,
                 *         2,
                 *         3
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["TransformRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "rotation": [
                     *         0.7071067811865476,
                     *         0,
                     *         0,
                     *         -0.7071067811865476
                     *       ],
                     *       "translation": [
                     *         -2,
                     *         1,
                     *         -3
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["TransformResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    mean_v1_transforms_mean_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "rotation": [
                 *         [
                 *           1,
                 *           0,
                 *           0,
                 *           0
                 *         ],
                 *         [
                 *           0.7071067811865476,
                 *           0,
                 *           0,
                 *           0.7071067811865476
                 *         ]
                 *       ],
                 *       "translation": [
                 *         [
                 *           0,
                 *           0,
                 *           0
                 *         ],
                 *         [
                 *           2,
                 *           4,
                 *           6
                 *         ]
                 *       ],
                 *       "weights": [
                 *         3,
                 *         1
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["TransformMeanRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "rotation": [
                     *         0.9870874576374967,
                     *         0,
                     *         0,
                     *         0.16018224300696723
                     *       ],
                     *       "translation": [
                     *         0.5,
                     *         1,
                     *         1.5
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["TransformResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    power_v1_transforms_power_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "exponent": [
                 *         2,
                 *         -1
                 *       ],
                 *       "rotation": [
                 *         0.7071067811865476,
                 *         0,
                 *         0,
                 *         0.7071067811865476
                 *       ],
                 *       "translation": [
                 *         1,
                 *         0,
                 *         0
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["TransformPowerRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "rotation": [
                     *         [
                     *           6.123233995736766e-17,
                     *           0,
                     *           0,
                     *           1
                     *         ],
                     *         [
                     *           0.7071067811865476,
                     *           0,
                     *           0,
                     *           -0.7071067811865476
                     *         ]
                     *       ],
                     *       "translation": [
                     *         [
                     *           0.9999999999999998,
                     *           1.0000000000000002,
                     *           0
                     *         ],
                     *         [
                     *           0,
                     *           1,
                     *           0
                     *         ]
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["TransformResponse"];
                };
            };
            /** @description Request body is not JSON */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    to_dual_quaternion_v1_transforms_to_dual_quaternion_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
                /** @description Only with an application/x-npy body. Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1. */
                normalize?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "rotation": [
                 *         0.5,
                 *         0.5,
                 *         0.5,
                 *         0.5
                 *       ],
                 *       "translation": [
                 *         1,
                 *         2,
                 *         3
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["TransformRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "dual_quaternion": [
                     *         0.5,
                     *         0.5,
                     *         0.5,
                     *         0.5,
                     *         -1.5,
                     *         0,
                     *         1,
                     *         0.5
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["DualQuaternionResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    to_exp_coords_v1_transforms_to_exp_coords_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
                /** @description Only with an application/x-npy body. Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1. */
                normalize?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "rotation": [
                 *         0,
                 *         0,
                 *         0,
                 *         1
                 *       ],
                 *       "translation": [
                 *         1,
                 *         2,
                 *         3
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["TransformRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "exp_coords": [
                     *         0,
                     *         0,
                     *         3.141592653589793,
                     *         3.141592653589793,
                     *         -1.5707963267948963,
                     *         3
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["ExpCoordsResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    to_matrix_v1_transforms_to_matrix_post: {
        parameters: {
            query?: {
                /** @description Only with an application/x-npy body. Component order of every quaternion in the request and the response. */
                order?: string;
                /** @description Only with an application/x-npy body. Normalize any non-zero quaternion instead of rejecting one whose norm is not within the unit tolerance of 1. */
                normalize?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "rotation": [
                 *         0.7071067811865476,
                 *         0,
                 *         0,
                 *         0.7071067811865476
                 *       ],
                 *       "translation": [
                 *         1,
                 *         2,
                 *         3
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["TransformRequest"];
                "application/x-npy": string;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "matrix": [
                     *         [
                     *           0,
                     *           -1,
                     *           0,
                     *           1
                     *         ],
                     *         [
                     *           1,
                     *           0,
                     *           0,
                     *           2
                     *         ],
                     *         [
                     *           0,
                     *           0,
                     *           1,
                     *           3
                     *         ],
                     *         [
                     *           0,
                     *           0,
                     *           0,
                     *           1
                     *         ]
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["HomogeneousMatrixResponse"];
                    "application/x-npy": string;
                };
            };
            /** @description Request body is not JSON (or not a .npy file) */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Not acceptable */
            406: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request too large */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Unsupported media type */
            415: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Request does not satisfy the contract */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Internal server error */
            500: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
}
