"""What the bench, load, attack and scale runs share: ``servers`` (a server process, its
process tree and memory, a CPU hog), ``wrk`` (one wrk process, one request kind, every answer
checked), ``wire`` (HTTP requests, .npy bytes, answers checked against the core) and
``report`` (tables, goals, result files)."""
