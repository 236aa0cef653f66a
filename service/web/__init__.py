"""What people see in a browser: the playground at ``/`` and the API docs, all self-hosted."""
