// Generated from openapi/openapi.json by scripts/generate.mjs: do not edit.
// `npm run generate` rewrites it, `npm run check` fails where it is out of date.
export {};
