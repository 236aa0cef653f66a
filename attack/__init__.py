"""``make attack``: the service under adversarial traffic on loopback (see attack/run.py)."""
