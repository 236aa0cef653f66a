/**
 * The form of the generated table of endpoints (src/generated/endpoints.ts), which the one
 * request function (wire.ts) reads.
 */

/**
 * An array field of a request or a response: its name, the shape of one item ([] a number,
 * [3] a vector, [3, 3] a matrix; null for a length the call decides, as Euler angles' one to
 * three), and how many items it holds: "either" one item or a list, "many" only a list,
 * "one" only one item (a result of the whole set, such as a mean), "elements" a list of
 * objects whose fields are array fields (the transforms of a composition).
 */
export interface FieldSpec {
  readonly name: string;
  readonly item: readonly (number | null)[];
  readonly count: "either" | "many" | "one" | "elements";
  /** A field of flags (true or false), not of numbers. */
  readonly flag: boolean;
  /** A result field the answer holds only where the call asks for it. */
  readonly optional?: boolean;
  readonly elements?: readonly FieldSpec[];
}

/** A .npy form: the fields side by side in each row, and those given in the query. */
export interface NpyForm {
  readonly rows: readonly string[];
  readonly query: readonly string[];
}

/** One POST operation. */
export interface EndpointSpec {
  readonly operationId: string;
  /** The array fields of the request, in the order the service declares them. */
  readonly arrays: readonly FieldSpec[];
  /** The request's other fields: flags, names, counts (query parameters with a .npy body). */
  readonly options: readonly string[];
  readonly required: readonly string[];
  readonly results: readonly FieldSpec[];
  /**
   * How the operation takes a .npy body (null: it does not): its forms, whether it answers
   * one, and the results side by side in each row of that answer.
   */
  readonly npy: {
    readonly forms: readonly NpyForm[];
    readonly answers: boolean;
    readonly answer: readonly string[];
  } | null;
}
