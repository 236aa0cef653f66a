"""Serving requests: pure-ASGI middleware, the direct path past FastAPI's dependency solving,
where work runs (event loop or thread pool), and shared dependencies."""
