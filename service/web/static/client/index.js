/**
 * versor-client: a typed client for versor, the HTTP service for unit quaternions and 3D
 * rotations. ES modules with no dependency beyond the platform's fetch: it runs in browsers
 * (imported as an ES module file, no bundler) and in Node 18+.
 */
export { VersorClient, DEFAULT_URL, retryAfterSeconds, } from "./client.js";
export { VersorError, ClientError, BadRequest, NotFound, MethodNotAllowed, NotAcceptable, RequestTimeout, PayloadTooLarge, UnsupportedMediaType, InvalidInput, ServerError, Unavailable, MalformedAnswer, ConnectionFailed, errorClass, } from "./errors.js";
export { METHODS, everyOperationHasAMethod } from "./methods.js";
export { ENDPOINTS } from "./generated/endpoints.js";
export { npyBytes, readNpy } from "./npy.js";
export { NPY_MIN_ITEMS } from "./wire.js";
