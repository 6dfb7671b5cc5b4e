"""Parallel TD3 training: actors and one learner that talk only through a buffer directory.

``buffer_dir`` (layout, weights, ledger), ``episode_file`` (one episode per safetensors file) and
``ingest`` (exactly-once consumption, quarantine) are the protocol (docs/buffer_protocol.md);
``actor`` and ``learner`` are the two roles, each holding its lock in the directory (``locks``:
one owner, one process per actor id), ``supervisor`` runs them locally for ``train``;
``checkpoints``, ``tensorboard`` and ``curves`` keep and show the run. Importing the package
loads nothing heavy: torch is imported by the modules that need it.
"""

__all__ = ["actor", "buffer_dir", "checkpoints", "commands", "config", "curves", "episode_file",
           "ingest", "learner", "locks", "supervisor", "tensorboard"]
