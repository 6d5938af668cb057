"""The locomotion task, batch-first (``locomotion``), and its typed configuration (``config``)."""
