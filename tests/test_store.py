"""The SQLite store: migrations, refusing a newer schema, revisions, jobs by key, blobs."""

from __future__ import annotations

import sqlite3
from pathlib import Path

import pytest

from controlcore.errors import UnknownNameError
from controlcore.runtime.run import RunRecord, RunStatus
from controlcore.synthesis import plant_from_modal
from controlcore.synthesis.reference import REFERENCE_BOX, reference_model
from controlcore.synthesis.store import ControllerStore
from controlcore.synthesis.synthesize import synthesize
from server.store import Database, DuplicateError, JobStatus, Store, StoreError
from server.store.controllers import DatabaseControllerStore
from server.store.migrations import MIGRATIONS, Migration


def test_a_new_database_is_at_the_latest_version_in_wal_mode(tmp_path: Path) -> None:
    db = Database(tmp_path / "t.db")
    assert db.version == len(MIGRATIONS)
    assert db.one("PRAGMA journal_mode")[0] == "wal"  # type: ignore[index]
    db.close()
    assert Database(tmp_path / "t.db").version == len(MIGRATIONS)  # reopening changes nothing


def test_migrations_apply_in_order_from_an_older_version(tmp_path: Path) -> None:
    extra = Migration(len(MIGRATIONS) + 1, "a column", ("ALTER TABLE programs ADD note TEXT",))
    Database(tmp_path / "t.db").close()
    db = Database(tmp_path / "t.db", (*MIGRATIONS, extra))
    assert db.version == extra.version
    columns = [r["name"] for r in db.all("PRAGMA table_info(programs)")]
    assert "note" in columns


def test_a_database_of_a_newer_taskbench_is_refused_with_the_versions(tmp_path: Path) -> None:
    path = tmp_path / "t.db"
    Database(path).close()
    with sqlite3.connect(path) as conn:
        conn.execute("INSERT INTO schema_version VALUES (99, 'future', 0)")
    newest = max(m.version for m in MIGRATIONS)
    with pytest.raises(StoreError, match=rf"schema version 99, newer .* \(up to {newest}\)"):
        Database(path)


def test_a_failed_migration_leaves_the_database_as_it_was(tmp_path: Path) -> None:
    Database(tmp_path / "t.db").close()
    bad = Migration(len(MIGRATIONS) + 1, "broken", ("CREATE TABLE x (a)", "NOT SQL"))
    with pytest.raises(StoreError):
        Database(tmp_path / "t.db", (*MIGRATIONS, bad))
    db = Database(tmp_path / "t.db")
    assert db.version == len(MIGRATIONS)
    assert db.one("SELECT name FROM sqlite_master WHERE name = 'x'") is None


def test_documents_count_revisions_and_refuse_duplicates(tmp_path: Path) -> None:
    store = Store.open(tmp_path)
    first = store.programs.create("p", {"a": 1})
    with pytest.raises(DuplicateError):
        store.programs.create("p", {"a": 2})
    second, created = store.programs.replace("p", {"a": 3})
    assert (first.revision, second.revision, created) == (1, 2, False)
    assert second.created_at == first.created_at and store.programs.get("p").document == {"a": 3}  # type: ignore[union-attr]
    assert store.programs.delete("p") and not store.programs.delete("p")


def test_runs_left_open_are_marked_interrupted(tmp_path: Path) -> None:
    store = Store.open(tmp_path)
    done = RunRecord("a", {}, "ur5", status=RunStatus.SUCCEEDED)
    store.runs.insert(done, None)
    store.runs.insert(RunRecord("b", {}, "ur5", status=RunStatus.RUNNING), "p")
    store.runs.insert(RunRecord("c", {}, "ur5"), None)
    assert store.runs.interrupt_unfinished("gone") == ["b", "c"]
    b = store.runs.get("b")
    assert b is not None and b.record.status is RunStatus.INTERRUPTED and b.record.reason == "gone"
    assert store.runs.get("a").record.status is RunStatus.SUCCEEDED  # type: ignore[union-attr]
    assert [r.record.id for r in store.runs.newest(10)] == ["c", "b", "a"]


def test_a_job_key_returns_the_first_job(tmp_path: Path) -> None:
    jobs = Store.open(tmp_path).jobs
    job, created = jobs.create("k1", "h1", "p", {"force": 1.0}, None)
    again, created_again = jobs.create("k1", "h2", "q", {}, None)
    assert created and not created_again and again.id == job.id and again.request_hash == "h1"
    other, _ = jobs.create("k2", "h", "p", {}, None)
    assert jobs.next_queued() == job
    assert jobs.cancel_queued(job.id, "no") and jobs.next_queued() == other
    assert jobs.get(job.id).status is JobStatus.CANCELLED  # type: ignore[union-attr]
    assert not jobs.cancel_queued(job.id, "again")


def test_models_and_controllers_are_stored_by_id_with_robot_and_axis(tmp_path: Path) -> None:
    store = Store.open(tmp_path)
    model = store.models.put("ur5", "z", {"poles": [1.0, 2.0]}, {"run": "r1"})
    store.models.put("panda", "z", {"poles": [3.0]})
    controller = store.controllers.put("ur5", "z", {"K": [[1.0]]}, {"model": model.id})
    assert store.models.get(model.id).data == {"poles": [1.0, 2.0]}
    assert store.models.get(model.id).metadata == {"run": "r1"}
    assert [m.robot for m in store.models.find(robot="ur5")] == ["ur5"]
    assert store.controllers.get(controller.id).metadata["model"] == model.id
    with pytest.raises(UnknownNameError, match="unknown identified model 'nope'"):
        store.models.get("nope")
    assert store.models.delete(model.id) and store.models.find(robot="ur5") == []


def test_the_synthesis_service_can_keep_its_controllers_in_the_database(tmp_path: Path) -> None:
    store = Store.open(tmp_path)
    result = synthesize(plant_from_modal(reference_model()), 2.0, REFERENCE_BOX, 100.0, 75.0,
                        125.0, tolerance=0.3, time_limit=0.0)  # one bisection step  # fmt: skip
    controllers: ControllerStore = DatabaseControllerStore(store.controllers, "ur5", "z")  # mypy
    cid = controllers.save(result, "axis-z")
    assert controllers.list() == ["axis-z"]
    loaded = controllers.load(cid)
    assert loaded.to_dict() == result.to_dict()
    assert store.controllers.get(cid).metadata["delta"] == result.delta
    assert DatabaseControllerStore(store.controllers, "panda", "z").list() == []
