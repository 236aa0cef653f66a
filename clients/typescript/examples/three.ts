/**
 * three.js and versor: a three.js `Quaternion` is [x, y, z, w], versor's `order: "xyzw"`, so
 * a client made with that order takes `quaternion.toArray()` and gives arrays for
 * `Quaternion.fromArray`; a geometry's position buffer (a Float32Array of rows x, y, z) goes
 * as it is, in one .npy request, and comes back as typed rows for a new attribute.
 *
 * Run: `node build/examples/three.js http://127.0.0.1:8000` (after `npm test` built it).
 */

import { BoxGeometry, BufferGeometry, Euler, Float32BufferAttribute, Quaternion } from "three";

import { VersorClient } from "../src/index.js";

/** `geometry` with every vertex rotated by `rotation` on the server. */
export async function rotateGeometry(
  versor: VersorClient,
  geometry: BufferGeometry,
  rotation: Quaternion,
): Promise<BufferGeometry> {
  const positions = geometry.getAttribute("position").array as Float32Array;
  const rotated = await versor.rotate(rotation.toArray(), positions); // Float64Array of rows
  const moved = geometry.clone();
  moved.setAttribute("position", new Float32BufferAttribute(rotated, 3));
  return moved;
}

/** A rotation from versor, as a three.js Quaternion. */
export async function fromEuler(versor: VersorClient, sequence: string, angles: number[]): Promise<Quaternion> {
  return new Quaternion().fromArray(await versor.fromEuler(sequence, angles));
}

async function main(baseUrl: string): Promise<void> {
  const versor = new VersorClient({ baseUrl, order: "xyzw" });
  const turn = new Quaternion().setFromEuler(new Euler(0.3, -1.2, 2.0, "XYZ"));
  const box = new BoxGeometry(1, 2, 3, 8, 8, 8);
  const moved = await rotateGeometry(versor, box, turn);
  const ours = moved.getAttribute("position");
  const theirs = box.clone().applyQuaternion(turn).getAttribute("position");
  let worst = 0;
  for (let i = 0; i < ours.array.length; i++) worst = Math.max(worst, Math.abs(ours.array[i]! - theirs.array[i]!));
  const same = await fromEuler(versor, "XYZ", [0.3, -1.2, 2.0]);
  console.log(`${ours.count} vertices rotated; largest difference from three.js: ${worst.toExponential(1)}`);
  console.log(`from-euler "XYZ" vs three.js Euler "XYZ": angle between ${same.angleTo(turn).toExponential(1)} rad`);
}

if (import.meta.url === `file://${process.argv[1]}`) {
  await main(process.argv[2] ?? "http://127.0.0.1:8000");
}
