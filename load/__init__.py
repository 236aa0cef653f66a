"""The load run: ``python -m load.run`` (``make load``); see README.md here."""
