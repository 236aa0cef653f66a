"""Pure NumPy quaternion and rotation kernels.

Conventions used throughout (and by the HTTP layer on top):

* A quaternion is ``[w, x, y, z]``, scalar first, as an array of shape (N, 4).
* A rotation matrix has shape (N, 3, 3), row-major, acting on column vectors: p' = R p.
* Points and axes have shape (N, 3); angles are radians, shape (N,).
* Binary kernels broadcast their leading axis like NumPy: (N, 4) with (1, 4) or (N, 4).

Nothing here validates input: callers pass finite arrays of the documented shapes and, where a
kernel says so, unit quaternions. No function here imports a web framework or loops per item.
"""
