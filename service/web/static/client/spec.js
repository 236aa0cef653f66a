/**
 * The form of the generated table of endpoints (src/generated/endpoints.ts), which the one
 * request function (wire.ts) reads.
 */
export {};
