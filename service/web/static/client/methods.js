/**
 * The method entries: every operation of the spec named once, with what the spec does not
 * say (how a batch over the server's limits is split, which arguments are a whole set
 * rather than items). The request and answer fields, item shapes and .npy forms come from
 * the generated table (src/generated/endpoints.ts).
 *
 * A new operation in the spec, once regenerated, fails the type check here
 * (`everyOperationHasAMethod` names it) until it has an entry, and the client
 * (`VersorClient implements Methods`) until it has the method.
 */
const q = "/v1/quaternions";
const r = "/v1/rotations";
const t = "/v1/transforms";
export const METHODS = {
    multiply: { path: `${q}/multiply`, split: "items" },
    add: { path: `${q}/add`, split: "items" },
    conjugate: { path: `${q}/conjugate`, split: "items" },
    norm: { path: `${q}/norm`, split: "items" },
    inverse: { path: `${q}/inverse`, split: "items" },
    normalize: { path: `${q}/normalize`, split: "items" },
    compose: { path: `${r}/compose`, split: "reduce" },
    toMatrix: { path: `${r}/to-matrix`, split: "items" },
    fromMatrix: { path: `${r}/from-matrix`, split: "items" },
    rotate: { path: `${r}/rotate`, split: "items" },
    fromAxisAngle: { path: `${r}/from-axis-angle`, split: "items" },
    toAxisAngle: { path: `${r}/to-axis-angle`, split: "items" },
    fromEuler: { path: `${r}/from-euler`, split: "items" },
    toEuler: { path: `${r}/to-euler`, split: "items" },
    fromRotationVector: { path: `${r}/from-rotation-vector`, split: "items" },
    toRotationVector: { path: `${r}/to-rotation-vector`, split: "items" },
    fromMrp: { path: `${r}/from-mrp`, split: "items" },
    toMrp: { path: `${r}/to-mrp`, split: "items" },
    fromDavenport: { path: `${r}/from-davenport`, split: "items" },
    toDavenport: { path: `${r}/to-davenport`, split: "items" },
    slerp: { path: `${r}/slerp`, split: "items" },
    interpolate: { path: `${r}/interpolate`, split: "none", sets: ["times", "rotations"] },
    power: { path: `${r}/power`, split: "items" },
    mean: { path: `${r}/mean`, split: "none", sets: ["rotations", "weights"] },
    angleBetween: { path: `${r}/angle-between`, split: "items" },
    alignVectors: { path: `${r}/align-vectors`, split: "none", sets: ["a", "b", "weights"] },
    random: { path: `${r}/random`, split: "none" },
    group: { path: `${r}/group`, split: "none" },
    canonical: { path: `${r}/canonical`, split: "items" },
    transformToMatrix: { path: `${t}/to-matrix`, split: "items" },
    transformFromMatrix: { path: `${t}/from-matrix`, split: "items" },
    transformFromExpCoords: { path: `${t}/from-exp-coords`, split: "items" },
    transformToExpCoords: { path: `${t}/to-exp-coords`, split: "items" },
    transformFromDualQuaternion: { path: `${t}/from-dual-quaternion`, split: "items" },
    transformToDualQuaternion: { path: `${t}/to-dual-quaternion`, split: "items" },
    transformCompose: { path: `${t}/compose`, split: "items" },
    transformInverse: { path: `${t}/inverse`, split: "items" },
    transformApply: { path: `${t}/apply`, split: "items" },
    transformPower: { path: `${t}/power`, split: "items" },
    transformMean: { path: `${t}/mean`, split: "none", sets: ["rotation", "translation", "weights"] },
    transformInterpolate: { path: `${t}/interpolate`, split: "none", sets: ["times", "rotation", "translation"] },
};
/**
 * True, of type `true`, while every operation of the spec has a method entry; else the type
 * is the paths without one, and this line fails the type check, naming them.
 */
export const everyOperationHasAMethod = true;
