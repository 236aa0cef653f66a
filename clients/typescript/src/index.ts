/**
 * versor-client: a typed client for versor, the HTTP service for unit quaternions and 3D
 * rotations. ES modules with no dependency beyond the platform's fetch: it runs in browsers
 * (imported as an ES module file, no bundler) and in Node 18+.
 */

export {
  VersorClient,
  DEFAULT_URL,
  retryAfterSeconds,
  type Alignment,
  type AxisAngle,
  type ClientOptions,
  type EulerAngles,
  type GroupName,
  type Interpolation,
  type Transform,
  type TransformElement,
} from "./client.js";
export {
  VersorError,
  ClientError,
  BadRequest,
  NotFound,
  MethodNotAllowed,
  NotAcceptable,
  RequestTimeout,
  PayloadTooLarge,
  UnsupportedMediaType,
  InvalidInput,
  ServerError,
  Unavailable,
  MalformedAnswer,
  ConnectionFailed,
  errorClass,
  type ErrorItem,
  type Problem,
} from "./errors.js";
export { METHODS, everyOperationHasAMethod, type MethodName } from "./methods.js";
export { ENDPOINTS, type OperationPath } from "./generated/endpoints.js";
export type { components, paths } from "./generated/openapi.js";
export { npyBytes, readNpy, type NpyArray } from "./npy.js";
export type { EndpointSpec, FieldSpec, NpyForm } from "./spec.js";
export type {
  Batch,
  Flags,
  Flat,
  Item,
  Kind,
  Many,
  One,
  Options,
  Order,
  Out,
  Rank,
  RequestBody,
  ResponseBody,
} from "./types.js";
export { NPY_MIN_ITEMS, type Limits, type Wire } from "./wire.js";
