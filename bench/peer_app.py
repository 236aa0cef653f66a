"""The peer for small requests: plain FastAPI endpoints doing the same work as versor's.

Written the way the FastAPI tutorial writes a request body: a pydantic model with
``list[float]`` fields, an ``async def`` endpoint, the arithmetic in plain Python, a response
model as the return type. Each endpoint takes one item (one pair, one quaternion, one point,
one axis and angle), checks what versor checks for it (four components, a unit quaternion,
a non-zero axis) and answers with versor's field names, so the benchmark can check that both
servers agree before it times them. It has no request ids, metrics, access log or limits.

``python bench/peer_app.py --port P`` serves it with uvicorn (uvloop and httptools, one
worker) on 127.0.0.1.
"""

import argparse
import math

import uvicorn
from fastapi import FastAPI, HTTPException
from pydantic import BaseModel

app = FastAPI(title="small-request peer")

UNIT_TOLERANCE = 1e-6


class Pair(BaseModel):
    a: list[float]
    b: list[float]


class Product(BaseModel):
    product: list[float]


class Quaternion(BaseModel):
    quaternion: list[float]


class Matrix(BaseModel):
    matrix: list[list[float]]


class RotateIn(BaseModel):
    quaternion: list[float]
    points: list[float]


class Points(BaseModel):
    points: list[float]


class AxisAngle(BaseModel):
    axis: list[float]
    angle: float


class Health(BaseModel):
    status: str
    version: str


def length(values: list[float], n: int, name: str) -> None:
    if len(values) != n:
        raise HTTPException(status_code=422, detail=f"{name} must have {n} components")


def unit(q: list[float]) -> tuple[float, float, float, float]:
    """q divided by its norm, which must be within the tolerance of 1."""
    length(q, 4, "quaternion")
    norm = math.sqrt(sum(c * c for c in q))
    if abs(norm - 1) > UNIT_TOLERANCE:
        raise HTTPException(status_code=422, detail="quaternion must be of unit norm")
    w, x, y, z = (c / norm for c in q)
    return w, x, y, z


@app.get("/health")
async def health() -> Health:
    return Health(status="ok", version="peer")


@app.post("/multiply")
async def multiply(pair: Pair) -> Product:
    length(pair.a, 4, "a")
    length(pair.b, 4, "b")
    w1, x1, y1, z1 = pair.a
    w2, x2, y2, z2 = pair.b
    return Product(
        product=[
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ]
    )


@app.post("/to-matrix")
async def to_matrix(body: Quaternion) -> Matrix:
    w, x, y, z = unit(body.quaternion)
    return Matrix(
        matrix=[
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


@app.post("/rotate")
async def rotate(body: RotateIn) -> Points:
    w, x, y, z = unit(body.quaternion)
    length(body.points, 3, "points")
    px, py, pz = body.points
    # p' = p + 2w (v × p) + 2 v × (v × p)
    tx, ty, tz = 2 * (y * pz - z * py), 2 * (z * px - x * pz), 2 * (x * py - y * px)
    return Points(
        points=[
            px + w * tx + (y * tz - z * ty),
            py + w * ty + (z * tx - x * tz),
            pz + w * tz + (x * ty - y * tx),
        ]
    )


@app.post("/from-axis-angle")
async def from_axis_angle(body: AxisAngle) -> Quaternion:
    length(body.axis, 3, "axis")
    norm = math.sqrt(sum(c * c for c in body.axis))
    if norm == 0:
        raise HTTPException(status_code=422, detail="axis must be non-zero")
    s = math.sin(body.angle / 2) / norm
    return Quaternion(quaternion=[math.cos(body.angle / 2), *(c * s for c in body.axis)])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--port", type=int, required=True)
    args = parser.parse_args()
    uvicorn.run(
        app, host="127.0.0.1", port=args.port, loop="uvloop", http="httptools", log_level="warning"
    )


if __name__ == "__main__":
    main()
