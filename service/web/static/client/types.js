/**
 * The types of the methods' arguments and results.
 *
 * An array argument takes one item (a number, `[w, x, y, z]`, a 3×3 matrix as three rows),
 * a batch of items as nested arrays, or a batch as a typed array of rows (a `Float64Array` or
 * `Float32Array` of N·4 numbers for N quaternions, row after row: three.js's buffers). A result
 * takes the form of the arguments: one item where every argument was one item, nested arrays
 * where a batch came as nested arrays, a `Float64Array` of rows (`Uint8Array` of 1 and 0 for
 * flags) where a batch came as a typed array.
 */
export {};
