"""Wire formats: reading request bodies (JSON and .npy), media types, and writing answers."""
