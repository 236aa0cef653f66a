/**
 * The errors: one `VersorError` per problem document the service answers with.
 *
 * The service answers every error with an RFC 9457 problem (`application/problem+json`):
 * `type`, `title`, `status`, `detail`, and `errors`, a list of `{pointer, message}` (or
 * `{parameter, message}` for a query parameter) capped at 50, with `error_count` the total.
 * The error thrown carries all of it; its class says the status.
 */
/** How many item errors `message` shows: enough to see the pattern, short enough to read. */
export const SHOWN_ERRORS = 5;
function where(item) {
    if (item.pointer !== undefined)
        return item.pointer === "" ? "(body)" : item.pointer;
    return item.parameter !== undefined ? `?${item.parameter}` : "(body)";
}
/**
 * An error answer from the service; a subclass per status (`InvalidInput` for 422, ...), and
 * `MalformedAnswer` for a success answer that does not hold what was asked for.
 *
 * `errors` names the offending items by JSON pointer into the request as the client sent it:
 * `/points/7` is item 7 of `points`. For a batch split into several requests, the pointers
 * are shifted to name items of the whole batch; with a `.npy` body, `/7` is row 7 of the batch.
 */
export class VersorError extends Error {
    status;
    type;
    title;
    detail;
    /** The item errors, at most 50 (`errorCount` has the total). */
    errors;
    errorCount;
    /** The answer's X-Request-ID, to find it in the server's log. */
    requestId;
    constructor(problem) {
        super(problem.detail);
        this.name = new.target.name;
        this.status = problem.status;
        this.type = problem.type;
        this.title = problem.title;
        this.detail = problem.detail;
        this.errors = problem.errors ?? [];
        this.errorCount = Math.max(problem.errorCount ?? 0, this.errors.length);
        this.requestId = problem.requestId;
        this.message = this.describe();
    }
    /** The status, title and detail, then the first item errors, one a line. */
    describe() {
        const lines = [`${this.status} ${this.title}: ${this.detail}`];
        for (const item of this.errors.slice(0, SHOWN_ERRORS)) {
            lines.push(`  ${where(item)}: ${item.message}`);
        }
        const hidden = this.errorCount - Math.min(this.errors.length, SHOWN_ERRORS);
        if (hidden > 0)
            lines.push(`  ... and ${hidden} more (${this.errorCount} errors in all)`);
        return lines.join("\n");
    }
    /** The same error with other item errors (pointers renumbered for a split batch). */
    withErrors(errors) {
        this.errors = errors;
        this.message = this.describe();
        return this;
    }
}
/** A 4xx answer: the request is at fault and sending it again will not help. */
export class ClientError extends VersorError {
}
/** 400: the body is not JSON or not .npy. */
export class BadRequest extends ClientError {
}
/** 404: no such endpoint at this base URL (a server older than the client?). */
export class NotFound extends ClientError {
}
/** 405: the path does not take this method. */
export class MethodNotAllowed extends ClientError {
}
/** 406: the endpoint cannot answer in the media type asked for. */
export class NotAcceptable extends ClientError {
}
/** 408: the body took longer than the server's VERSOR_BODY_TIMEOUT to arrive. */
export class RequestTimeout extends ClientError {
}
/**
 * 413: a body or a field over the server's limits (the client splits batches to fit the
 * limits /health reports, so this means a single item or a list of the whole set too large).
 */
export class PayloadTooLarge extends ClientError {
}
/** 415: a content type the endpoint does not take. */
export class UnsupportedMediaType extends ClientError {
}
/**
 * 422: the request parses but breaks the contract: a quaternion not of unit norm, a
 * reflection for a rotation matrix, lengths that do not pair, a number that is not finite
 * (this one raised by the client before anything is sent)... `errors` says where.
 */
export class InvalidInput extends ClientError {
}
/** A 5xx answer. */
export class ServerError extends VersorError {
}
/** 503: the server is overloaded (it said so with Retry-After, and the retries ran out). */
export class Unavailable extends ServerError {
}
/**
 * A 2xx answer that does not hold what the request asked for: another number of items than
 * were sent, items of another shape, a result field missing, values that are not finite
 * numbers, a body that is not JSON or .npy. The server, or a proxy in front of it, is at
 * fault; no part of the answer is returned. `status` is the answer's, `detail` says what.
 */
export class MalformedAnswer extends VersorError {
}
/**
 * No answer at all: the connection was refused, reset or timed out, after the retries.
 * Not a VersorError (there is no problem document); `cause` is the platform's error.
 */
export class ConnectionFailed extends Error {
    url;
    attempts;
    constructor(message, url, attempts, cause) {
        super(message, { cause });
        this.name = "ConnectionFailed";
        this.url = url;
        this.attempts = attempts;
    }
}
/** The service's type and title for a request that breaks the contract (a 422). */
export const INVALID_TYPE = "urn:versor:problem:invalid";
export const INVALID_TITLE = "Request does not satisfy the contract";
const BY_STATUS = {
    400: BadRequest,
    404: NotFound,
    405: MethodNotAllowed,
    406: NotAcceptable,
    408: RequestTimeout,
    413: PayloadTooLarge,
    415: UnsupportedMediaType,
    422: InvalidInput,
    503: Unavailable,
};
const PHRASES = {
    400: "Bad Request",
    404: "Not Found",
    405: "Method Not Allowed",
    406: "Not Acceptable",
    408: "Request Timeout",
    413: "Content Too Large",
    415: "Unsupported Media Type",
    422: "Unprocessable Content",
    500: "Internal Server Error",
    502: "Bad Gateway",
    503: "Service Unavailable",
    504: "Gateway Timeout",
};
/** The error class for an error status. */
export function errorClass(status) {
    const known = BY_STATUS[status];
    if (known !== undefined)
        return known;
    if (status >= 500)
        return ServerError;
    return status >= 400 ? ClientError : VersorError;
}
function errorItem(entry) {
    if (typeof entry !== "object" || entry === null)
        return undefined;
    const { message, pointer, parameter } = entry;
    if (typeof message !== "string")
        return undefined;
    return {
        message,
        ...(typeof pointer === "string" ? { pointer } : {}),
        ...(typeof parameter === "string" ? { parameter } : {}),
    };
}
/**
 * The error of an error answer: from its problem document, or, for an answer that is not
 * one (a proxy's error page), from its status and the start of its body.
 */
export function errorFromAnswer(status, headers, body) {
    const phrase = PHRASES[status] ?? "Error";
    const requestId = headers.get("x-request-id") ?? undefined;
    const Class = errorClass(status);
    const text = new TextDecoder().decode(body);
    let document;
    if ((headers.get("content-type") ?? "").startsWith("application/problem+json")) {
        try {
            document = JSON.parse(text);
        }
        catch {
            document = undefined;
        }
    }
    if (typeof document !== "object" || document === null || Array.isArray(document)) {
        const start = text.slice(0, 300).trim();
        return new Class({ status, type: "about:blank", title: phrase, detail: start || phrase, requestId });
    }
    const fields = document;
    const raw = Array.isArray(fields["errors"]) ? fields["errors"] : [];
    const errors = raw.map(errorItem).filter((item) => item !== undefined);
    const count = fields["error_count"];
    const text_ = (value, fallback) => typeof value === "string" ? value : fallback;
    return new Class({
        status,
        type: text_(fields["type"], "about:blank"),
        title: text_(fields["title"], phrase),
        detail: text_(fields["detail"], phrase),
        errors,
        errorCount: typeof count === "number" && Number.isInteger(count) ? count : errors.length,
        requestId,
    });
}
/** The error for a success answer that is not what was asked for. */
export function malformed(status, headers, detail) {
    return new MalformedAnswer({
        status,
        type: "about:blank",
        title: "Malformed answer",
        detail,
        requestId: headers.get("x-request-id") ?? undefined,
    });
}
