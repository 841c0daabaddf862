"""One module per ``baton`` subcommand, each with ``register(subparsers)``."""
