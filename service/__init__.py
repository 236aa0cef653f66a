"""versor: unit quaternions and 3D rotations over HTTP."""

from importlib.metadata import version

__version__ = version("versor")
