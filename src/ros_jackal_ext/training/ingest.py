"""Exactly-once consumption of the actors' episode files by the learner.

The ledger maps each actor id to the highest sequence number consumed. Actors number their
episodes 0, 1, 2, ... and publish them in order, so one integer per actor says what was seen.
A quarantined file does not count as consumed: the ledger only ever moves to the number of an
episode that was read and accepted, so no stray or corrupt file can make a genuine one look
consumed. A consumed file is not deleted at once: it moves to ``actor_<K>/ingested/`` and is
deleted only after a checkpoint that contains its transitions (:meth:`Ingestor.commit`). After a
crash, :meth:`Ingestor.recover` puts the files consumed after the last checkpoint back in line and
drops the ones the checkpoint already holds, so a resumed learner neither loses nor double counts.
"""

from __future__ import annotations

import itertools
import logging
from pathlib import Path

from ros_jackal_ext.errors import BufferError
from ros_jackal_ext.training.buffer_dir import BufferDir, is_regular, kind_of
from ros_jackal_ext.training.episode_file import CollectedEpisode, EpisodeSpec, read_episode

__all__ = ["Ingestor"]

log = logging.getLogger(__name__)


class Ingestor:
    """Reads new episodes in (actor, seq) order, quarantining bad files."""

    def __init__(self, buffer: BufferDir, spec: EpisodeSpec, ledger: dict[int, int] | None = None):
        self.buffer = buffer
        self.spec = spec
        self.ledger: dict[int, int] = dict(ledger or {})
        self.quarantined = 0
        self._turn = 0

    def recover(self) -> None:
        """Reconcile the directory with a ledger loaded from a checkpoint (or an empty one)."""
        self.commit()  # what the checkpoint holds is gone; what is left was consumed after it
        for actor in self.buffer.actor_ids():
            high = self.ledger.get(actor, -1)
            for _seq, path in self.buffer.ingested(actor):  # its transitions are not in the buffer
                path.replace(self.buffer.actor_dir(actor) / path.name)
            for seq, path in self.buffer.pending(actor):
                if seq <= high:  # kept in quarantine, not deleted: it may be someone's data
                    msg = f"expected a sequence number above {high}, got {seq}: the " \
                          "checkpoint holds that number already"
                    self.buffer.quarantine(path, str(BufferError(msg, where=path, field="seq")))
                    self.quarantined += 1
        self.buffer.write_ledger(self.ledger)

    def poll(self, max_steps: int | None = None) -> list[CollectedEpisode]:
        """All complete new episodes (or enough to exceed ``max_steps`` transitions)."""
        episodes: list[CollectedEpisode] = []
        steps = 0
        # Round robin over actors (each in seq order), starting one actor later each poll, so
        # that a budget-limited poll never starves an actor while back-pressure keeps it idle.
        actors = self.buffer.actor_ids()
        if actors:
            turn = self._turn % len(actors)
            actors = actors[turn:] + actors[:turn]
            self._turn += 1
        queues = [[(actor, seq, path) for seq, path in self.buffer.pending(actor)]
                  for actor in actors]
        before = dict(self.ledger)
        try:
            for round_ in itertools.zip_longest(*queues):
                for item in round_:
                    if item is None or (max_steps is not None and steps >= max_steps):
                        continue
                    episode = self._take(*item)
                    if episode is not None:
                        episodes.append(episode)
                        steps += episode.length
            if episodes or self.quarantined:
                self.buffer.write_ledger(self.ledger)
        except BaseException:
            # The caller never gets this poll's episodes: un-count them, so that a checkpoint
            # written on the way out (the learner's finally) does not claim them. They wait in
            # ingested/ and recover() puts them back in line.
            self.ledger = before
            raise
        return episodes

    def commit(self) -> None:
        """A checkpoint now holds everything consumed: delete the consumed files."""
        for actor in self.buffer.actor_ids():
            high = self.ledger.get(actor, -1)
            for seq, path in self.buffer.ingested(actor):
                if seq <= high:
                    path.unlink(missing_ok=True)

    def _take(self, actor: int, seq: int, path: Path) -> CollectedEpisode | None:
        high = self.ledger.get(actor, -1)
        if seq <= high:  # quarantined rather than deleted: the learner never deletes a pending file
            msg = f"expected a sequence number above {high} (the ledger), got {seq}: consumed"
            self.buffer.quarantine(path, str(BufferError(msg, where=path, field="seq")))
            self.quarantined += 1
            return None
        try:
            if not is_regular(path):  # FIFO, symlink, device, folder: never opened
                msg = f"expected a regular file, got {kind_of(path)}"
                raise BufferError(msg, where=path)
            episode = read_episode(path, self.spec)
            if (episode.actor_id, episode.seq) != (actor, seq):
                msg = f"expected actor {actor} seq {seq} (from the path), got " \
                      f"actor {episode.actor_id} seq {episode.seq}"
                raise BufferError(msg, where=path, field="episode")
        except FileNotFoundError:  # gone between listing and reading (another learner?)
            return None
        except BufferError as err:
            # The ledger does not move: a stray file far ahead of the actor must not make the
            # genuine episodes below its number look consumed (they would be deleted).
            self.buffer.quarantine(path, str(err))
            self.quarantined += 1
            return None
        self.buffer.mark_ingested(path)  # first: if the move fails, nothing was counted
        self.ledger[actor] = seq
        return episode
