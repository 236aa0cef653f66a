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

import type { OperationPath } from "./generated/endpoints.js";
import type { paths } from "./generated/openapi.js";
import type { Flat, Order } from "./wire.js";

export type { Flat, Order };

/** The rank of one item: 0 a number, 1 a vector or a quaternion, 2 a matrix. */
export type Rank = 0 | 1 | 2;

/** One item of rank R as arguments take it. */
export type One<R extends Rank> = R extends 0
  ? number
  : R extends 1
    ? readonly number[]
    : readonly (readonly number[])[];

/** A batch of items of rank R: nested arrays, or a typed array of rows. */
export type Many<R extends Rank> = readonly One<R>[] | Flat;

/** One item or a batch of them. */
export type Batch<R extends Rank> = One<R> | Many<R>;

/** How an argument came: one item, nested arrays of items, or a typed array of rows. */
export type Kind<T, R extends Rank> = T extends Flat ? "flat" : T extends One<R> ? "one" : "many";

/** One item of rank R as results give it. */
export type Item<R extends Rank> = R extends 0 ? number : R extends 1 ? number[] : number[][];

/**
 * A result of rank R for arguments of kinds K: one item where every argument was one item, a
 * Float64Array of rows where one was a typed array, else nested arrays.
 */
export type Out<K, R extends Rank> = [K] extends ["one"]
  ? Item<R>
  : "flat" extends K
    ? Float64Array
    : Item<R>[];

/** Flags (true or false) for arguments of kinds K: a Uint8Array of 1 and 0 for typed rows. */
export type Flags<K> = [K] extends ["one"] ? boolean : "flat" extends K ? Uint8Array : boolean[];

/** The JSON request body of an operation, as the spec declares it. */
export type RequestBody<P extends OperationPath> = paths[P] extends {
  post: { requestBody: { content: { "application/json": infer B } } };
}
  ? B
  : never;

/** The JSON answer of an operation, as the spec declares it. */
export type ResponseBody<P extends OperationPath> = paths[P] extends {
  post: { responses: { 200: { content: { "application/json": infer B } } } };
}
  ? B
  : never;

/**
 * The options of a call: the request's fields that are not taken as arguments, each
 * optional (left out, the server's default applies; `order` is the client's). Their types
 * are the spec's.
 */
export type Options<P extends OperationPath, Taken extends string = never> = {
  [K in Exclude<keyof RequestBody<P>, Taken>]?: RequestBody<P>[K];
};
