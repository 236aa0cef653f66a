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
import { METHODS, type MethodName, type Methods } from "./methods.js";
import type {
  Batch,
  Flags,
  Flat,
  Item,
  Kind,
  Many,
  One,
  Options,
  Out,
} from "./types.js";
import {
  exchange,
  readLimits,
  type Answer,
  type Limits,
  type Order,
  type Request,
  type Results,
  type Session,
  type Wire,
} from "./wire.js";

export const DEFAULT_URL = "http://127.0.0.1:8000";

/** How a client is made; every field may be left out. */
export interface ClientOptions {
  /**
   * Where the server is: "http://127.0.0.1:8000" by default, or, in a page the service serves,
   * that page's origin.
   */
  readonly baseUrl?: string;
  /** The order of quaternions in calls that do not name one: "wxyz" (default) or "xyzw". */
  readonly order?: Order;
  /** "auto" picks .npy or JSON by batch size; "json" or "npy" force one (npy where taken). */
  readonly wire?: Wire;
  /** Milliseconds for each request, its answer read (default 60000). */
  readonly timeout?: number;
  /** How many times a request is retried after a 503 with Retry-After or a failed connection. */
  readonly retries?: number;
  /** The most seconds spent waiting between retries of one request, in all (default 30). */
  readonly retryTime?: number;
  /** Headers sent with every request (authorization, say). */
  readonly headers?: Readonly<Record<string, string>>;
  /** The fetch to use (default the platform's). */
  readonly fetch?: typeof fetch;
}

/** The axis and angle of rotations (the angle in [0, π]; the identity about [1, 0, 0]). */
export interface AxisAngle<K> {
  axis: Out<K, 1>;
  angle: Out<K, 0>;
}

/**
 * Euler (or Davenport) angles and, per item, whether it is at gimbal lock: there the third
 * angle is 0 and the first carries the whole rotation.
 */
export interface EulerAngles<K> {
  angles: Out<K, 1>;
  gimbal_lock: Flags<K>;
}

/** Rotations at the times asked for and, where asked for, their rates (body frame). */
export interface Interpolation<K> {
  quaternion: Out<K, 1>;
  angular_velocity?: Out<K, 1>;
  angular_acceleration?: Out<K, 1>;
}

/** The rotation best aligning two sets of vectors, and how well. */
export interface Alignment {
  quaternion: number[];
  /** The root of the weighted sum of squared residuals. */
  rssd: number;
  /** False where the rotation is not unique. */
  well_defined: boolean;
  /** The 3×3 sensitivity matrix, where asked for. */
  sensitivity?: number[][];
}

/**
 * Rigid transforms x ↦ R_q x + t: the rotation (a unit quaternion in the call's order) applied
 * first, then the translation, both in the fixed frame.
 */
export interface Transform<K> {
  rotation: Out<K, 1>;
  translation: Out<K, 1>;
}

/** One element of a composition: a transform, or a batch of them, as two fields. */
export interface TransformElement {
  readonly rotation: Batch<1>;
  readonly translation: Batch<1>;
}

/** A point group's name: "I", "O", "T", "Cn" or "Dn". */
export type GroupName = "I" | "O" | "T" | `C${number}` | `D${number}`;

const GROUP_ORDERS: Record<string, number> = { I: 60, O: 24, T: 12 };

function groupOrder(name: string): number | undefined {
  if (name in GROUP_ORDERS) return GROUP_ORDERS[name];
  const match = /^([CD])([1-9][0-9]*)$/.exec(name);
  if (match === null) return undefined; // the service says what is wrong with it
  const n = Number(match[2]);
  return match[1] === "C" ? n : 2 * n;
}

function defaultUrl(): string {
  const location = (globalThis as { location?: { origin?: unknown } }).location;
  return typeof location?.origin === "string" && location.origin.startsWith("http")
    ? location.origin
    : DEFAULT_URL;
}

function sleep(seconds: number): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, seconds * 1000));
}

/** Retry-After as seconds: a number of seconds or an HTTP date; undefined for neither. */
export function retryAfterSeconds(value: string): number | undefined {
  const text = value.trim();
  if (/^[0-9]+$/.test(text)) return Number(text);
  const when = Date.parse(text);
  return Number.isNaN(when) ? undefined : Math.max(0, (when - Date.now()) / 1000);
}

/** A client of a versor server. */
export class VersorClient implements Methods {
  readonly baseUrl: string;
  readonly order: Order;
  readonly wire: Wire;
  readonly timeout: number;
  readonly retries: number;
  readonly retryTime: number;
  readonly #headers: Readonly<Record<string, string>>;
  readonly #fetch: typeof fetch;
  readonly #session: Session;

  constructor(options: ClientOptions = {}) {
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
  limits(): Promise<Limits> {
    return readLimits(this.#session);
  }

  /** Seconds to wait before retry number `attempt` (1, 2, ...), or undefined to give up. */
  retryDelay(attempt: number, waited: number, retryAfter: string | undefined): number | undefined {
    if (attempt > this.retries) return undefined;
    const wait = retryAfter === undefined ? 0.1 * 2 ** (attempt - 1) : retryAfterSeconds(retryAfter);
    if (wait === undefined || waited + wait > this.retryTime) return undefined;
    return wait;
  }

  async #send(request: Request): Promise<Answer> {
    let url = this.baseUrl + request.path;
    if (request.query !== undefined && Object.keys(request.query).length > 0) {
      url += "?" + new URLSearchParams(request.query).toString();
    }
    let waited = 0;
    for (let attempt = 1; ; attempt++) {
      let wait: number | undefined;
      try {
        const response = await this.#fetch(url, {
          method: request.method,
          headers: { ...this.#headers, ...request.headers },
          ...(request.body !== undefined ? { body: request.body } : {}),
          signal: AbortSignal.timeout(this.timeout),
        });
        const body = new Uint8Array(await response.arrayBuffer());
        const answer: Answer = { status: response.status, headers: response.headers, body };
        const retryAfter = response.status === 503 ? response.headers.get("retry-after") : null;
        if (retryAfter === null) return answer;
        wait = this.retryDelay(attempt, waited, retryAfter);
        if (wait === undefined) return answer;
      } catch (error) {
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

  #call(
    name: MethodName,
    arrays: Record<string, unknown>,
    options: object,
    extra: { items?: Record<string, readonly number[]>; asks?: readonly string[]; count?: number } = {},
  ): Promise<Results> {
    const entry = METHODS[name];
    return exchange(
      {
        path: entry.path,
        arrays,
        options: options as Record<string, unknown>,
        split: entry.split,
        ...("sets" in entry ? { sets: entry.sets } : {}),
        ...extra,
      },
      this.#session,
    );
  }

  // --- quaternions -------------------------------------------------------------------------

  /** The Hamilton product a·b of any finite quaternions. */
  async multiply<A extends Batch<1>, B extends Batch<1>>(
    a: A,
    b: B,
    options: Options<"/v1/quaternions/multiply", "a" | "b"> = {},
  ): Promise<Out<Kind<A, 1> | Kind<B, 1>, 1>> {
    return (await this.#call("multiply", { a, b }, options))["product"] as never;
  }

  /** The component-wise sum a + b. */
  async add<A extends Batch<1>, B extends Batch<1>>(
    a: A,
    b: B,
    options: Options<"/v1/quaternions/add", "a" | "b"> = {},
  ): Promise<Out<Kind<A, 1> | Kind<B, 1>, 1>> {
    return (await this.#call("add", { a, b }, options))["sum"] as never;
  }

  /** The conjugate (w, −x, −y, −z). */
  async conjugate<Q extends Batch<1>>(
    quaternion: Q,
    options: Options<"/v1/quaternions/conjugate", "quaternion"> = {},
  ): Promise<Out<Kind<Q, 1>, 1>> {
    return (await this.#call("conjugate", { quaternion }, options))["conjugate"] as never;
  }

  /** The Euclidean norm ‖q‖, correct at every finite magnitude. */
  async norm<Q extends Batch<1>>(
    quaternion: Q,
    options: Options<"/v1/quaternions/norm", "quaternion"> = {},
  ): Promise<Out<Kind<Q, 1>, 0>> {
    return (await this.#call("norm", { quaternion }, options))["norm"] as never;
  }

  /** The inverse q̄ / ‖q‖² (a zero quaternion is an InvalidInput). */
  async inverse<Q extends Batch<1>>(
    quaternion: Q,
    options: Options<"/v1/quaternions/inverse", "quaternion"> = {},
  ): Promise<Out<Kind<Q, 1>, 1>> {
    return (await this.#call("inverse", { quaternion }, options))["inverse"] as never;
  }

  /** The unit quaternion q / ‖q‖ (a zero quaternion is an InvalidInput). */
  async normalize<Q extends Batch<1>>(
    quaternion: Q,
    options: Options<"/v1/quaternions/normalize", "quaternion"> = {},
  ): Promise<Out<Kind<Q, 1>, 1>> {
    return (await this.#call("normalize", { quaternion }, options))["quaternion"] as never;
  }

  // --- rotations ---------------------------------------------------------------------------

  /**
   * The one rotation equal to applying `rotations` (at least one) in order: [q1, q2, q3]
   * gives q3·q2·q1. Split over the server's limits, the parts' products are composed again.
   */
  async compose(
    rotations: Many<1>,
    options: Options<"/v1/rotations/compose", "rotations"> = {},
  ): Promise<number[]> {
    return (await this.#call("compose", { rotations }, options))["quaternion"] as never;
  }

  /**
   * The rotation matrices R_q of unit quaternions, each three rows. Quaternions must be of
   * unit norm within the server's tolerance, or pass `normalize: true`.
   */
  async toMatrix<Q extends Batch<1>>(
    quaternion: Q,
    options: Options<"/v1/rotations/to-matrix", "quaternion"> = {},
  ): Promise<Out<Kind<Q, 1>, 2>> {
    return (await this.#call("toMatrix", { quaternion }, options))["matrix"] as never;
  }

  /**
   * The canonical unit quaternions (w ≥ 0) of rotation matrices (three rows each, or typed
   * rows of 9). Matrices must be orthonormal with det > 0 to the server's tolerance, or pass
   * `orthonormalize: true` for the nearest rotation of any non-singular matrix.
   */
  async fromMatrix<M extends Batch<2>>(
    matrix: M,
    options: Options<"/v1/rotations/from-matrix", "matrix"> = {},
  ): Promise<Out<Kind<M, 2>, 1>> {
    return (await this.#call("fromMatrix", { matrix }, options))["quaternion"] as never;
  }

  /**
   * Points rotated by unit quaternions, q·(0, p)·q̄ (with `inverse: true` by the inverse
   * rotation): one quaternion with many points, many with one, or N with N.
   */
  async rotate<Q extends Batch<1>, P extends Batch<1>>(
    quaternion: Q,
    points: P,
    options: Options<"/v1/rotations/rotate", "quaternion" | "points"> = {},
  ): Promise<Out<Kind<Q, 1> | Kind<P, 1>, 1>> {
    return (await this.#call("rotate", { quaternion, points }, options))["points"] as never;
  }

  /** The unit quaternions of rotations by `angle` (radians) about `axis` (non-zero). */
  async fromAxisAngle<A extends Batch<1>, T extends Batch<0>>(
    axis: A,
    angle: T,
    options: Options<"/v1/rotations/from-axis-angle", "axis" | "angle"> = {},
  ): Promise<Out<Kind<A, 1> | Kind<T, 0>, 1>> {
    return (await this.#call("fromAxisAngle", { axis, angle }, options))["quaternion"] as never;
  }

  /** The unit axis and the angle in [0, π] of unit quaternions, the same for q and −q. */
  async toAxisAngle<Q extends Batch<1>>(
    quaternion: Q,
    options: Options<"/v1/rotations/to-axis-angle", "quaternion"> = {},
  ): Promise<AxisAngle<Kind<Q, 1>>> {
    return (await this.#call("toAxisAngle", { quaternion }, options)) as never;
  }

  // --- representations ---------------------------------------------------------------------

  /**
   * The unit quaternions of Euler angles, one angle per letter of `sequence` (1 to 3): x, y, z
   * for extrinsic rotations (about the fixed axes, in the written order), X, Y, Z for
   * intrinsic ones (about the moving body's axes). SciPy's `Rotation.from_euler(seq, angles)`.
   */
  async fromEuler<E extends Batch<1>>(
    sequence: string,
    angles: E,
    options: Options<"/v1/rotations/from-euler", "sequence" | "angles"> = {},
  ): Promise<Out<Kind<E, 1>, 1>> {
    if (typeof sequence !== "string") {
      throw new TypeError("fromEuler: the sequence comes first, as in SciPy");
    }
    return (
      await this.#call("fromEuler", { angles }, { ...options, sequence }, {
        items: { angles: [sequence.length] },
      })
    )["quaternion"] as never;
  }

  /**
   * The Euler angles about the axes of a 3-letter `sequence` (see fromEuler) of unit
   * quaternions, and per item whether it is at gimbal lock (there the third angle is 0).
   */
  async toEuler<Q extends Batch<1>>(
    quaternion: Q,
    sequence: string,
    options: Options<"/v1/rotations/to-euler", "quaternion" | "sequence"> = {},
  ): Promise<EulerAngles<Kind<Q, 1>>> {
    return (await this.#call("toEuler", { quaternion }, { ...options, sequence })) as never;
  }

  /** The unit quaternions of rotation vectors (axis times angle; zero is the identity). */
  async fromRotationVector<V extends Batch<1>>(
    rotation_vector: V,
    options: Options<"/v1/rotations/from-rotation-vector", "rotation_vector"> = {},
  ): Promise<Out<Kind<V, 1>, 1>> {
    const results = await this.#call("fromRotationVector", { rotation_vector }, options);
    return results["quaternion"] as never;
  }

  /** The rotation vectors (unit axis times the angle in [0, π]) of unit quaternions. */
  async toRotationVector<Q extends Batch<1>>(
    quaternion: Q,
    options: Options<"/v1/rotations/to-rotation-vector", "quaternion"> = {},
  ): Promise<Out<Kind<Q, 1>, 1>> {
    const results = await this.#call("toRotationVector", { quaternion }, options);
    return results["rotation_vector"] as never;
  }

  /** The unit quaternions (w ≥ 0) of modified Rodrigues parameters. */
  async fromMrp<V extends Batch<1>>(
    mrp: V,
    options: Options<"/v1/rotations/from-mrp", "mrp"> = {},
  ): Promise<Out<Kind<V, 1>, 1>> {
    return (await this.#call("fromMrp", { mrp }, options))["quaternion"] as never;
  }

  /** The modified Rodrigues parameters (‖p‖ ≤ 1) of unit quaternions. */
  async toMrp<Q extends Batch<1>>(
    quaternion: Q,
    options: Options<"/v1/rotations/to-mrp", "quaternion"> = {},
  ): Promise<Out<Kind<Q, 1>, 1>> {
    return (await this.#call("toMrp", { quaternion }, options))["mrp"] as never;
  }

  /**
   * The unit quaternions of three angles about three `axes` (one triple for every item, or
   * one per item), SciPy's `Rotation.from_davenport(axes, order, angles)` whose `order` is
   * `kind` here: "extrinsic" ("e") or "intrinsic" ("i").
   */
  async fromDavenport<X extends Batch<2>, E extends Batch<1>>(
    axes: X,
    kind: "extrinsic" | "intrinsic" | "e" | "i",
    angles: E,
    options: Options<"/v1/rotations/from-davenport", "axes" | "kind" | "angles"> = {},
  ): Promise<Out<Kind<X, 2> | Kind<E, 1>, 1>> {
    const results = await this.#call("fromDavenport", { axes, angles }, { ...options, kind });
    return results["quaternion"] as never;
  }

  /** The three angles about `axes` (see fromDavenport) of unit quaternions. */
  async toDavenport<Q extends Batch<1>, X extends Batch<2>>(
    quaternion: Q,
    axes: X,
    kind: "extrinsic" | "intrinsic" | "e" | "i",
    options: Options<"/v1/rotations/to-davenport", "quaternion" | "axes" | "kind"> = {},
  ): Promise<EulerAngles<Kind<Q, 1> | Kind<X, 2>>> {
    return (await this.#call("toDavenport", { quaternion, axes }, { ...options, kind })) as never;
  }

  // --- paths between rotations -------------------------------------------------------------

  /**
   * The rotations at fractions `t` in [0, 1] of the shortest arcs from `start` to `end`, at
   * constant angular velocity; start, end and t pair up like NumPy broadcasting.
   */
  async slerp<S extends Batch<1>, E extends Batch<1>, T extends Batch<0>>(
    start: S,
    end: E,
    t: T,
    options: Options<"/v1/rotations/slerp", "start" | "end" | "t"> = {},
  ): Promise<Out<Kind<S, 1> | Kind<E, 1> | Kind<T, 0>, 1>> {
    return (await this.#call("slerp", { start, end, t }, options))["quaternion"] as never;
  }

  /**
   * The rotations at the times `at` of a path through the keyframe `rotations` at strictly
   * increasing `times` (at least 2): `method` "slerp" (SciPy's Slerp) or "cubic" (SciPy's
   * RotationSpline); `derivatives` 1 adds the angular velocity, 2 also the acceleration. One
   * request whatever its size (the path is of all the keyframes).
   */
  async interpolate<T extends Batch<0>>(
    times: Many<0>,
    rotations: Many<1>,
    at: T,
    options: Options<"/v1/rotations/interpolate", "times" | "rotations" | "at">,
  ): Promise<Interpolation<Kind<T, 0>>> {
    const derivatives = options.derivatives ?? 0;
    const rates = ["angular_velocity", "angular_acceleration"].slice(0, derivatives);
    return (await this.#call("interpolate", { times, rotations, at }, options, { asks: rates })) as never;
  }

  /** q^p, the rotation by p times the angle of q about the same axis (SciPy's `__pow__`). */
  async power<Q extends Batch<1>, P extends Batch<0>>(
    quaternion: Q,
    exponent: P,
    options: Options<"/v1/rotations/power", "quaternion" | "exponent"> = {},
  ): Promise<Out<Kind<Q, 1> | Kind<P, 0>, 1>> {
    return (await this.#call("power", { quaternion, exponent }, options))["quaternion"] as never;
  }

  // --- statistics --------------------------------------------------------------------------

  /**
   * The weighted chordal L2 mean of unit quaternions (`weights` ≥ 0, not all 0, default all
   * 1), as SciPy's `Rotation.mean`, with the canonical sign. One request whatever its size.
   */
  async mean(
    rotations: Many<1>,
    options: Omit<Options<"/v1/rotations/mean", "rotations">, "weights"> & {
      weights?: Many<0>;
    } = {},
  ): Promise<number[]> {
    const { weights, ...rest } = options;
    return (await this.#call("mean", { rotations, weights }, rest))["quaternion"] as never;
  }

  /** The angle in [0, π] of the rotation taking unit quaternion a to b. */
  async angleBetween<A extends Batch<1>, B extends Batch<1>>(
    a: A,
    b: B,
    options: Options<"/v1/rotations/angle-between", "a" | "b"> = {},
  ): Promise<Out<Kind<A, 1> | Kind<B, 1>, 0>> {
    return (await this.#call("angleBetween", { a, b }, options))["angle"] as never;
  }

  /**
   * The rotation C minimizing ½ Σ wᵢ ‖aᵢ − C bᵢ‖² over pairs of non-zero vectors, as
   * SciPy's `Rotation.align_vectors(a, b)`; `primary: true` aligns the first pair exactly,
   * `sensitivity: true` adds the sensitivity matrix. One request whatever its size.
   */
  async alignVectors(
    a: Many<1>,
    b: Many<1>,
    options: Omit<Options<"/v1/rotations/align-vectors", "a" | "b">, "weights"> & {
      weights?: Many<0>;
    } = {},
  ): Promise<Alignment> {
    const { weights, ...rest } = options;
    const asks = rest.sensitivity === true ? ["sensitivity"] : [];
    return (await this.#call("alignVectors", { a, b, weights }, rest, { asks })) as never;
  }

  // --- sets of rotations -------------------------------------------------------------------

  /**
   * `count` rotations drawn uniformly (canonical sign); a `seed` (an integer in [0, 2^53 − 1])
   * gives the same ones every time. One request: over the server's item limit, InvalidInput.
   */
  async random(
    count: number,
    options: Options<"/v1/rotations/random", "count"> = {},
  ): Promise<Item<1>[]> {
    const extra = Number.isInteger(count) && count >= 0 ? { count } : {};
    return (await this.#call("random", {}, { ...options, count }, extra))["quaternion"] as never;
  }

  /**
   * The rotations of a finite rotation group (SciPy's `Rotation.create_group`), each once,
   * canonical: "I" (60), "O" (24), "T" (12), "Cn" (n) or "Dn" (2n); `axis` only with Cn, Dn.
   */
  async group(
    group: GroupName,
    options: Options<"/v1/rotations/group", "group"> = {},
  ): Promise<Item<1>[]> {
    const order = groupOrder(group);
    const extra = order === undefined ? {} : { count: order };
    return (await this.#call("group", {}, { ...options, group }, extra))["quaternion"] as never;
  }

  /** q or −q, whichever has w > 0 (w = 0: the first non-zero of x, y, z positive). */
  async canonical<Q extends Batch<1>>(
    quaternion: Q,
    options: Options<"/v1/rotations/canonical", "quaternion"> = {},
  ): Promise<Out<Kind<Q, 1>, 1>> {
    return (await this.#call("canonical", { quaternion }, options))["quaternion"] as never;
  }

  // --- rigid transforms --------------------------------------------------------------------

  /** The 4×4 homogeneous matrices [[R, t], [0, 0, 0, 1]] of transforms, each four rows. */
  async transformToMatrix<Q extends Batch<1>, T extends Batch<1>>(
    rotation: Q,
    translation: T,
    options: Options<"/v1/transforms/to-matrix", "rotation" | "translation"> = {},
  ): Promise<Out<Kind<Q, 1> | Kind<T, 1>, 2>> {
    const results = await this.#call("transformToMatrix", { rotation, translation }, options);
    return results["matrix"] as never;
  }

  /**
   * The transforms of 4×4 homogeneous matrices (last row exactly [0, 0, 0, 1]); the 3×3 block
   * is read as fromMatrix reads a rotation matrix (`orthonormalize: true` takes any).
   */
  async transformFromMatrix<M extends Batch<2>>(
    matrix: M,
    options: Options<"/v1/transforms/from-matrix", "matrix"> = {},
  ): Promise<Transform<Kind<M, 2>>> {
    return (await this.#call("transformFromMatrix", { matrix }, options)) as never;
  }

  /** The transforms of exponential coordinates [ω, ρ] (SciPy's `from_exp_coords`). */
  async transformFromExpCoords<E extends Batch<1>>(
    exp_coords: E,
    options: Options<"/v1/transforms/from-exp-coords", "exp_coords"> = {},
  ): Promise<Transform<Kind<E, 1>>> {
    return (await this.#call("transformFromExpCoords", { exp_coords }, options)) as never;
  }

  /** The exponential coordinates [ω, ρ] of transforms, the angle ‖ω‖ in [0, π]. */
  async transformToExpCoords<Q extends Batch<1>, T extends Batch<1>>(
    rotation: Q,
    translation: T,
    options: Options<"/v1/transforms/to-exp-coords", "rotation" | "translation"> = {},
  ): Promise<Out<Kind<Q, 1> | Kind<T, 1>, 1>> {
    const results = await this.#call("transformToExpCoords", { rotation, translation }, options);
    return results["exp_coords"] as never;
  }

  /** The transforms of unit dual quaternions [real, dual] (8 numbers each). */
  async transformFromDualQuaternion<D extends Batch<1>>(
    dual_quaternion: D,
    options: Options<"/v1/transforms/from-dual-quaternion", "dual_quaternion"> = {},
  ): Promise<Transform<Kind<D, 1>>> {
    return (await this.#call("transformFromDualQuaternion", { dual_quaternion }, options)) as never;
  }

  /** The unit dual quaternions [q, ½ (0, t)·q] of transforms (8 numbers each). */
  async transformToDualQuaternion<Q extends Batch<1>, T extends Batch<1>>(
    rotation: Q,
    translation: T,
    options: Options<"/v1/transforms/to-dual-quaternion", "rotation" | "translation"> = {},
  ): Promise<Out<Kind<Q, 1> | Kind<T, 1>, 1>> {
    const results = await this.#call("transformToDualQuaternion", { rotation, translation }, options);
    return results["dual_quaternion"] as never;
  }

  /**
   * The transforms applied in the order given: [T1, T2, T3] is T3 ∘ T2 ∘ T1. Each element's
   * fields are one item or a batch, all pairing like NumPy broadcasting.
   */
  async transformCompose<E extends readonly TransformElement[]>(
    transforms: E,
    options: Options<"/v1/transforms/compose", "transforms"> = {},
  ): Promise<Transform<Kind<E[number]["rotation"], 1> | Kind<E[number]["translation"], 1>>> {
    return (await this.#call("transformCompose", { transforms }, options)) as never;
  }

  /** The inverse transforms (q̄, −R⁻¹ t). */
  async transformInverse<Q extends Batch<1>, T extends Batch<1>>(
    rotation: Q,
    translation: T,
    options: Options<"/v1/transforms/inverse", "rotation" | "translation"> = {},
  ): Promise<Transform<Kind<Q, 1> | Kind<T, 1>>> {
    return (await this.#call("transformInverse", { rotation, translation }, options)) as never;
  }

  /** Points moved by transforms, R p + t (with `inverse: true`, R⁻¹ (p − t)). */
  async transformApply<Q extends Batch<1>, T extends Batch<1>, P extends Batch<1>>(
    rotation: Q,
    translation: T,
    points: P,
    options: Options<"/v1/transforms/apply", "rotation" | "translation" | "points"> = {},
  ): Promise<Out<Kind<Q, 1> | Kind<T, 1> | Kind<P, 1>, 1>> {
    const results = await this.#call("transformApply", { rotation, translation, points }, options);
    return results["points"] as never;
  }

  /** Transforms to the power p: their twists scaled by p (SciPy's `**`). */
  async transformPower<Q extends Batch<1>, T extends Batch<1>, P extends Batch<0>>(
    rotation: Q,
    translation: T,
    exponent: P,
    options: Options<"/v1/transforms/power", "rotation" | "translation" | "exponent"> = {},
  ): Promise<Transform<Kind<Q, 1> | Kind<T, 1> | Kind<P, 0>>> {
    return (await this.#call("transformPower", { rotation, translation, exponent }, options)) as never;
  }

  /**
   * The mean of transforms: the rotations' chordal mean (as `mean`), the translations'
   * weighted mean. One request whatever its size.
   */
  async transformMean(
    rotation: Many<1>,
    translation: Many<1>,
    options: Omit<Options<"/v1/transforms/mean", "rotation" | "translation">, "weights"> & {
      weights?: Many<0>;
    } = {},
  ): Promise<Transform<"one">> {
    const { weights, ...rest } = options;
    return (await this.#call("transformMean", { rotation, translation, weights }, rest)) as never;
  }

  /**
   * The transforms at the times `at` of a path through keyframes (`rotation` and
   * `translation`, one per time, at strictly increasing `times`): `method` "screw" (ScLERP,
   * along the constant screw between consecutive keyframes) or "decoupled" (slerp and a
   * straight line). One request whatever its size.
   */
  async transformInterpolate<T extends Batch<0>>(
    times: Many<0>,
    rotation: Many<1>,
    translation: Many<1>,
    at: T,
    options: Options<"/v1/transforms/interpolate", "times" | "rotation" | "translation" | "at">,
  ): Promise<Transform<Kind<T, 0>>> {
    const results = await this.#call("transformInterpolate", { times, rotation, translation, at }, options);
    return results as never;
  }
}

export type { Batch, Flags, Flat, Item, Kind, Many, One, Options, Out };
