"""The naive baseline for batch rotation: a plain FastAPI endpoint with a pydantic body.

This is how the endpoint is usually first written: FastAPI parses the JSON, pydantic validates
``list[list[float]]``, the points go to NumPy and back with ``.tolist()``, and FastAPI
serializes the response model. The rotation itself is the service's own kernel, so the
comparison with the service measures only the handling of the request and the response.

``python bench/naive_app.py --port P`` serves it with uvicorn on 127.0.0.1.
"""

import argparse

import numpy as np
import uvicorn
from fastapi import FastAPI
from pydantic import BaseModel

from service.core import quaternion, rotation

app = FastAPI(title="naive rotate baseline")


class Body(BaseModel):
    quaternion: list[float]
    points: list[list[float]]


class Out(BaseModel):
    points: list[list[float]]


@app.get("/health")
def health() -> dict[str, str]:
    return {"status": "ok"}


@app.post("/rotate")
def rotate(body: Body) -> Out:
    q = quaternion.normalize(np.asarray([body.quaternion], dtype=np.float64))
    points = np.asarray(body.points, dtype=np.float64).reshape(-1, 3)
    return Out(points=rotation.rotate(q, points).tolist())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--port", type=int, required=True)
    args = parser.parse_args()
    uvicorn.run(app, host="127.0.0.1", port=args.port, log_level="warning")


if __name__ == "__main__":
    main()
