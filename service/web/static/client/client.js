/**
 * `VersorClient`: one method per endpoint of the service.
 *
 * Every method runs the one request function (wire.ts `exchange`) with its method entry
 * (methods.ts). Sending retries what is safe and worth retrying: a 503 that carries
 * Retry-After (the server is over its concurrency limit and says when to come back) and a
 * connection that failed, a bounded number of times within a bounded total wait. Every
 * endpoint of the service is a pure function of its request, so sending a request twice is
 * harmless. Other errors are not retried: the same request would get the same answer.
 *
 * Conventions (the service's): quaternions are [w, x, y, z] (`order: "xyzw"` for scalar-last,
 * three.js's `Quaternion` order, for the inputs and outputs of that call, or for every call of
 * a client made with it); rotation matrices act on column vectors (p' = R p) and are given
 * as three rows; angles are radians (or degrees with `degrees: true` where a method takes it).
 */
import { ConnectionFailed } from "./errors.js";
import { METHODS } from "./methods.js";
import { exchange, readLimits, } from "./wire.js";
export const DEFAULT_URL = "http://127.0.0.1:8000";
const GROUP_ORDERS = { I: 60, O: 24, T: 12 };
function groupOrder(name) {
    if (name in GROUP_ORDERS)
        return GROUP_ORDERS[name];
    const match = /^([CD])([1-9][0-9]*)$/.exec(name);
    if (match === null)
        return undefined; // the service says what is wrong with it
    const n = Number(match[2]);
    return match[1] === "C" ? n : 2 * n;
}
function defaultUrl() {
    const location = globalThis.location;
    return typeof location?.origin === "string" && location.origin.startsWith("http")
        ? location.origin
        : DEFAULT_URL;
}
function sleep(seconds) {
    return new Promise((resolve) => setTimeout(resolve, seconds * 1000));
}
/** Retry-After as seconds: a number of seconds or an HTTP date; undefined for neither. */
export function retryAfterSeconds(value) {
    const text = value.trim();
    if (/^[0-9]+$/.test(text))
        return Number(text);
    const when = Date.parse(text);
    return Number.isNaN(when) ? undefined : Math.max(0, (when - Date.now()) / 1000);
}
/** A client of a versor server. */
export class VersorClient {
    baseUrl;
    order;
    wire;
    timeout;
    retries;
    retryTime;
    #headers;
    #fetch;
    #session;
    constructor(options = {}) {
        const order = options.order ?? "wxyz";
        const wire = options.wire ?? "auto";
        if (order !== "wxyz" && order !== "xyzw") {
            throw new RangeError(`order: expected "wxyz" or "xyzw", got ${JSON.stringify(order)}`);
        }
        if (wire !== "auto" && wire !== "json" && wire !== "npy") {
            throw new RangeError(`wire: expected "auto", "json" or "npy", got ${JSON.stringify(wire)}`);
        }
        this.baseUrl = (options.baseUrl ?? defaultUrl()).replace(/\/+$/, "");
        this.order = order;
        this.wire = wire;
        this.timeout = options.timeout ?? 60_000;
        this.retries = options.retries ?? 3;
        this.retryTime = options.retryTime ?? 30;
        this.#headers = options.headers ?? {};
        this.#fetch = options.fetch ?? globalThis.fetch.bind(globalThis);
        this.#session = {
            wire,
            order,
            limits: undefined,
            send: (request) => this.#send(request),
        };
    }
    /**
     * The server's limits, `maxItems` and `maxBodyBytes` (undefined where the server reports
     * none), which batches are split to fit: asked of the server (`GET /health`) on first use,
     * by this method or by the first call that sends more than one item, then kept.
     */
    limits() {
        return readLimits(this.#session);
    }
    /** Seconds to wait before retry number `attempt` (1, 2, ...), or undefined to give up. */
    retryDelay(attempt, waited, retryAfter) {
        if (attempt > this.retries)
            return undefined;
        const wait = retryAfter === undefined ? 0.1 * 2 ** (attempt - 1) : retryAfterSeconds(retryAfter);
        if (wait === undefined || waited + wait > this.retryTime)
            return undefined;
        return wait;
    }
    async #send(request) {
        let url = this.baseUrl + request.path;
        if (request.query !== undefined && Object.keys(request.query).length > 0) {
            url += "?" + new URLSearchParams(request.query).toString();
        }
        let waited = 0;
        for (let attempt = 1;; attempt++) {
            let wait;
            try {
                const response = await this.#fetch(url, {
                    method: request.method,
                    headers: { ...this.#headers, ...request.headers },
                    ...(request.body !== undefined ? { body: request.body } : {}),
                    signal: AbortSignal.timeout(this.timeout),
                });
                const body = new Uint8Array(await response.arrayBuffer());
                const answer = { status: response.status, headers: response.headers, body };
                const retryAfter = response.status === 503 ? response.headers.get("retry-after") : null;
                if (retryAfter === null)
                    return answer;
                wait = this.retryDelay(attempt, waited, retryAfter);
                if (wait === undefined)
                    return answer;
            }
            catch (error) {
                // fetch rejects with a TypeError where no answer came (refused, reset, DNS...); a
                // timeout (an AbortSignal's) is not retried: the server may be working on it.
                const failed = error instanceof TypeError;
                wait = failed ? this.retryDelay(attempt, waited, undefined) : undefined;
                if (wait === undefined) {
                    const reason = error instanceof Error ? (error.cause instanceof Error ? `${error.message}: ${error.cause.message}` : error.message) : String(error);
                    const tries = attempt > 1 ? ` (${attempt} attempts in ${waited.toFixed(1)} s)` : "";
                    throw new ConnectionFailed(`${request.method} ${url}: ${reason}${tries}`, url, attempt, error);
                }
            }
            await sleep(wait);
            waited += wait;
        }
    }
    #call(name, arrays, options, extra = {}) {
        const entry = METHODS[name];
        return exchange({
            path: entry.path,
            arrays,
            options: options,
            split: entry.split,
            ...("sets" in entry ? { sets: entry.sets } : {}),
            ...extra,
        }, this.#session);
    }
    // --- quaternions -------------------------------------------------------------------------
    /** The Hamilton product a·b of any finite quaternions. */
    async multiply(a, b, options = {}) {
        return (await this.#call("multiply", { a, b }, options))["product"];
    }
    /** The component-wise sum a + b. */
    async add(a, b, options = {}) {
        return (await this.#call("add", { a, b }, options))["sum"];
    }
    /** The conjugate (w, −x, −y, −z). */
    async conjugate(quaternion, options = {}) {
        return (await this.#call("conjugate", { quaternion }, options))["conjugate"];
    }
    /** The Euclidean norm ‖q‖, correct at every finite magnitude. */
    async norm(quaternion, options = {}) {
        return (await this.#call("norm", { quaternion }, options))["norm"];
    }
    /** The inverse q̄ / ‖q‖² (a zero quaternion is an InvalidInput). */
    async inverse(quaternion, options = {}) {
        return (await this.#call("inverse", { quaternion }, options))["inverse"];
    }
    /** The unit quaternion q / ‖q‖ (a zero quaternion is an InvalidInput). */
    async normalize(quaternion, options = {}) {
        return (await this.#call("normalize", { quaternion }, options))["quaternion"];
    }
    // --- rotations ---------------------------------------------------------------------------
    /**
     * The one rotation equal to applying `rotations` (at least one) in order: [q1, q2, q3]
     * gives q3·q2·q1. Split over the server's limits, the parts' products are composed again.
     */
    async compose(rotations, options = {}) {
        return (await this.#call("compose", { rotations }, options))["quaternion"];
    }
    /**
     * The rotation matrices R_q of unit quaternions, each three rows. Quaternions must be of
     * unit norm within the server's tolerance, or pass `normalize: true`.
     */
    async toMatrix(quaternion, options = {}) {
        return (await this.#call("toMatrix", { quaternion }, options))["matrix"];
    }
    /**
     * The canonical unit quaternions (w ≥ 0) of rotation matrices (three rows each, or typed
     * rows of 9). Matrices must be orthonormal with det > 0 to the server's tolerance, or pass
     * `orthonormalize: true` for the nearest rotation of any non-singular matrix.
     */
    async fromMatrix(matrix, options = {}) {
        return (await this.#call("fromMatrix", { matrix }, options))["quaternion"];
    }
    /**
     * Points rotated by unit quaternions, q·(0, p)·q̄ (with `inverse: true` by the inverse
     * rotation): one quaternion with many points, many with one, or N with N.
     */
    async rotate(quaternion, points, options = {}) {
        return (await this.#call("rotate", { quaternion, points }, options))["points"];
    }
    /** The unit quaternions of rotations by `angle` (radians) about `axis` (non-zero). */
    async fromAxisAngle(axis, angle, options = {}) {
        return (await this.#call("fromAxisAngle", { axis, angle }, options))["quaternion"];
    }
    /** The unit axis and the angle in [0, π] of unit quaternions, the same for q and −q. */
    async toAxisAngle(quaternion, options = {}) {
        return (await this.#call("toAxisAngle", { quaternion }, options));
    }
    // --- representations ---------------------------------------------------------------------
    /**
     * The unit quaternions of Euler angles, one angle per letter of `sequence` (1 to 3): x, y, z
     * for extrinsic rotations (about the fixed axes, in the written order), X, Y, Z for
     * intrinsic ones (about the moving body's axes). SciPy's `Rotation.from_euler(seq, angles)`.
     */
    async fromEuler(sequence, angles, options = {}) {
        if (typeof sequence !== "string") {
            throw new TypeError("fromEuler: the sequence comes first, as in SciPy");
        }
        return (await this.#call("fromEuler", { angles }, { ...options, sequence }, {
            items: { angles: [sequence.length] },
        }))["quaternion"];
    }
    /**
     * The Euler angles about the axes of a 3-letter `sequence` (see fromEuler) of unit
     * quaternions, and per item whether it is at gimbal lock (there the third angle is 0).
     */
    async toEuler(quaternion, sequence, options = {}) {
        return (await this.#call("toEuler", { quaternion }, { ...options, sequence }));
    }
    /** The unit quaternions of rotation vectors (axis times angle; zero is the identity). */
    async fromRotationVector(rotation_vector, options = {}) {
        const results = await this.#call("fromRotationVector", { rotation_vector }, options);
        return results["quaternion"];
    }
    /** The rotation vectors (unit axis times the angle in [0, π]) of unit quaternions. */
    async toRotationVector(quaternion, options = {}) {
        const results = await this.#call("toRotationVector", { quaternion }, options);
        return results["rotation_vector"];
    }
    /** The unit quaternions (w ≥ 0) of modified Rodrigues parameters. */
    async fromMrp(mrp, options = {}) {
        return (await this.#call("fromMrp", { mrp }, options))["quaternion"];
    }
    /** The modified Rodrigues parameters (‖p‖ ≤ 1) of unit quaternions. */
    async toMrp(quaternion, options = {}) {
        return (await this.#call("toMrp", { quaternion }, options))["mrp"];
    }
    /**
     * The unit quaternions of three angles about three `axes` (one triple for every item, or
     * one per item), SciPy's `Rotation.from_davenport(axes, order, angles)` whose `order` is
     * `kind` here: "extrinsic" ("e") or "intrinsic" ("i").
     */
    async fromDavenport(axes, kind, angles, options = {}) {
        const results = await this.#call("fromDavenport", { axes, angles }, { ...options, kind });
        return results["quaternion"];
    }
    /** The three angles about `axes` (see fromDavenport) of unit quaternions. */
    async toDavenport(quaternion, axes, kind, options = {}) {
        return (await this.#call("toDavenport", { quaternion, axes }, { ...options, kind }));
    }
    // --- paths between rotations -------------------------------------------------------------
    /**
     * The rotations at fractions `t` in [0, 1] of the shortest arcs from `start` to `end`, at
     * constant angular velocity; start, end and t pair up like NumPy broadcasting.
     */
    async slerp(start, end, t, options = {}) {
        return (await this.#call("slerp", { start, end, t }, options))["quaternion"];
    }
    /**
     * The rotations at the times `at` of a path through the keyframe `rotations` at strictly
     * increasing `times` (at least 2): `method` "slerp" (SciPy's Slerp) or "cubic" (SciPy's
     * RotationSpline); `derivatives` 1 adds the angular velocity, 2 also the acceleration. One
     * request whatever its size (the path is of all the keyframes).
     */
    async interpolate(times, rotations, at, options) {
        const derivatives = options.derivatives ?? 0;
        const rates = ["angular_velocity", "angular_acceleration"].slice(0, derivatives);
        return (await this.#call("interpolate", { times, rotations, at }, options, { asks: rates }));
    }
    /** q^p, the rotation by p times the angle of q about the same axis (SciPy's `__pow__`). */
    async power(quaternion, exponent, options = {}) {
        return (await this.#call("power", { quaternion, exponent }, options))["quaternion"];
    }
    // --- statistics --------------------------------------------------------------------------
    /**
     * The weighted chordal L2 mean of unit quaternions (`weights` ≥ 0, not all 0, default all
     * 1), as SciPy's `Rotation.mean`, with the canonical sign. One request whatever its size.
     */
    async mean(rotations, options = {}) {
        const { weights, ...rest } = options;
        return (await this.#call("mean", { rotations, weights }, rest))["quaternion"];
    }
    /** The angle in [0, π] of the rotation taking unit quaternion a to b. */
    async angleBetween(a, b, options = {}) {
        return (await this.#call("angleBetween", { a, b }, options))["angle"];
    }
    /**
     * The rotation C minimizing ½ Σ wᵢ ‖aᵢ − C bᵢ‖² over pairs of non-zero vectors, as
     * SciPy's `Rotation.align_vectors(a, b)`; `primary: true` aligns the first pair exactly,
     * `sensitivity: true` adds the sensitivity matrix. One request whatever its size.
     */
    async alignVectors(a, b, options = {}) {
        const { weights, ...rest } = options;
        const asks = rest.sensitivity === true ? ["sensitivity"] : [];
        return (await this.#call("alignVectors", { a, b, weights }, rest, { asks }));
    }
    // --- sets of rotations -------------------------------------------------------------------
    /**
     * `count` rotations drawn uniformly (canonical sign); a `seed` (an integer in [0, 2^53 − 1])
     * gives the same ones every time. One request: over the server's item limit, InvalidInput.
     */
    async random(count, options = {}) {
        const extra = Number.isInteger(count) && count >= 0 ? { count } : {};
        return (await this.#call("random", {}, { ...options, count }, extra))["quaternion"];
    }
    /**
     * The rotations of a finite rotation group (SciPy's `Rotation.create_group`), each once,
     * canonical: "I" (60), "O" (24), "T" (12), "Cn" (n) or "Dn" (2n); `axis` only with Cn, Dn.
     */
    async group(group, options = {}) {
        const order = groupOrder(group);
        const extra = order === undefined ? {} : { count: order };
        return (await this.#call("group", {}, { ...options, group }, extra))["quaternion"];
    }
    /** q or −q, whichever has w > 0 (w = 0: the first non-zero of x, y, z positive). */
    async canonical(quaternion, options = {}) {
        return (await this.#call("canonical", { quaternion }, options))["quaternion"];
    }
    // --- rigid transforms --------------------------------------------------------------------
    /** The 4×4 homogeneous matrices [[R, t], [0, 0, 0, 1]] of transforms, each four rows. */
    async transformToMatrix(rotation, translation, options = {}) {
        const results = await this.#call("transformToMatrix", { rotation, translation }, options);
        return results["matrix"];
    }
    /**
     * The transforms of 4×4 homogeneous matrices (last row exactly [0, 0, 0, 1]); the 3×3 block
     * is read as fromMatrix reads a rotation matrix (`orthonormalize: true` takes any).
     */
    async transformFromMatrix(matrix, options = {}) {
        return (await this.#call("transformFromMatrix", { matrix }, options));
    }
    /** The transforms of exponential coordinates [ω, ρ] (SciPy's `from_exp_coords`). */
    async transformFromExpCoords(exp_coords, options = {}) {
        return (await this.#call("transformFromExpCoords", { exp_coords }, options));
    }
    /** The exponential coordinates [ω, ρ] of transforms, the angle ‖ω‖ in [0, π]. */
    async transformToExpCoords(rotation, translation, options = {}) {
        const results = await this.#call("transformToExpCoords", { rotation, translation }, options);
        return results["exp_coords"];
    }
    /** The transforms of unit dual quaternions [real, dual] (8 numbers each). */
    async transformFromDualQuaternion(dual_quaternion, options = {}) {
        return (await this.#call("transformFromDualQuaternion", { dual_quaternion }, options));
    }
    /** The unit dual quaternions [q, ½ (0, t)·q] of transforms (8 numbers each). */
    async transformToDualQuaternion(rotation, translation, options = {}) {
        const results = await this.#call("transformToDualQuaternion", { rotation, translation }, options);
        return results["dual_quaternion"];
    }
    /**
     * The transforms applied in the order given: [T1, T2, T3] is T3 ∘ T2 ∘ T1. Each element's
     * fields are one item or a batch, all pairing like NumPy broadcasting.
     */
    async transformCompose(transforms, options = {}) {
        return (await this.#call("transformCompose", { transforms }, options));
    }
    /** The inverse transforms (q̄, −R⁻¹ t). */
    async transformInverse(rotation, translation, options = {}) {
        return (await this.#call("transformInverse", { rotation, translation }, options));
    }
    /** Points moved by transforms, R p + t (with `inverse: true`, R⁻¹ (p − t)). */
    async transformApply(rotation, translation, points, options = {}) {
        const results = await this.#call("transformApply", { rotation, translation, points }, options);
        return results["points"];
    }
    /** Transforms to the power p: their twists scaled by p (SciPy's `**`). */
    async transformPower(rotation, translation, exponent, options = {}) {
        return (await this.#call("transformPower", { rotation, translation, exponent }, options));
    }
    /**
     * The mean of transforms: the rotations' chordal mean (as `mean`), the translations'
     * weighted mean. One request whatever its size.
     */
    async transformMean(rotation, translation, options = {}) {
        const { weights, ...rest } = options;
        return (await this.#call("transformMean", { rotation, translation, weights }, rest));
    }
    /**
     * The transforms at the times `at` of a path through keyframes (`rotation` and
     * `translation`, one per time, at strictly increasing `times`): `method` "screw" (ScLERP,
     * along the constant screw between consecutive keyframes) or "decoupled" (slerp and a
     * straight line). One request whatever its size.
     */
    async transformInterpolate(times, rotation, translation, at, options) {
        const results = await this.#call("transformInterpolate", { times, rotation, translation, at }, options);
        return results;
    }
}
