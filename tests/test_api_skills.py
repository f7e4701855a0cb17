"""User skill prototypes over REST: stored, merged into the library, built-ins protected."""

from __future__ import annotations

from pathlib import Path

from fastapi.testclient import TestClient

from tests.data_client import API, RUN_DONE, data_client, wait_for

GENTLE = {"name": "gentle_contact", "prototype": "move_into_contact", "description": "slow",
          "values": {"speed": 0.01, "contact_force": 1.5}}  # fmt: skip


def test_a_user_skill_is_added_to_the_library_and_runs(api: TestClient) -> None:
    response = api.post(f"{API}/skills", json=GENTLE)
    assert response.status_code == 201, response.text
    skill = response.json()["skill"]
    assert skill["chain"] == ["gentle_contact", "move_into_contact"] and not skill["builtin"]
    assert skill["values"]["contact_force"] == 1.5
    listed = {s["name"]: s for s in api.get(f"{API}/skills").json()}
    assert not listed["gentle_contact"]["builtin"] and listed["push"]["builtin"]
    program = {"kind": "program", "name": "gentle",
               "root": {"skill": "gentle_contact", "values": {"direction": "-z"}}}  # fmt: skip
    run = api.post(f"{API}/runs", json={"program": program})
    assert run.status_code == 201, run.text
    done = wait_for(api, f"{API}/runs/{run.json()['id']}", RUN_DONE)
    assert done["status"] == "succeeded" and [e["event"] for e in done["events"]] == [
        "contact", "done"
    ]  # fmt: skip


def test_builtins_cannot_be_replaced_deleted_or_shadowed(api: TestClient) -> None:
    push = {"name": "push", "prototype": "move", "values": {}}
    assert api.post(f"{API}/skills", json=push).status_code == 409
    response = api.put(f"{API}/skills/push", json=push)
    assert response.status_code == 403 and "built-in" in response.json()["detail"]
    assert api.delete(f"{API}/skills/push").status_code == 403


def test_a_skill_that_does_not_resolve_is_refused_naming_the_field(api: TestClient) -> None:
    response = api.post(f"{API}/skills", json={"name": "orphan", "prototype": "nothing"})
    assert response.status_code == 422
    assert response.json()["detail"][0]["loc"] == ["body", "prototype"]
    assert "unknown skill 'nothing'" in response.json()["detail"][0]["msg"]
    bad_name = api.post(f"{API}/skills", json={"name": "Bad Name", "prototype": "push"})
    assert bad_name.status_code == 422 and bad_name.json()["detail"][0]["loc"] == ["body", "name"]
    cycle = api.put(f"{API}/skills/loop_a", json={"name": "loop_a", "prototype": "loop_a"})
    assert cycle.status_code == 422 and "cycle" in cycle.json()["detail"][0]["msg"]


def test_replace_and_delete_a_user_skill_guarded_by_its_users(api: TestClient) -> None:
    base = {"name": "my_push", "prototype": "push", "values": {"force": 5.0}}
    assert api.put(f"{API}/skills/my_push", json=base).status_code == 201
    changed = api.put(f"{API}/skills/my_push", json={**base, "values": {"force": 6.0}})
    assert changed.status_code == 200 and changed.json()["skill"]["values"]["force"] == 6.0
    clone = {"name": "my_push_2", "prototype": "my_push"}
    assert api.post(f"{API}/skills", json=clone).status_code == 201
    children = [{"skill": "my_push", "values": {"axis": "-z"}},
                {"skill": "hold_pose", "priority": 1}]  # fmt: skip
    press = {"name": "press_mine", "kind": "concurrency", "children": children, "ends_on": ["t"],
             "monitors": [{"kind": "duration", "event": "t", "seconds": 0.5}]}  # fmt: skip
    program = {"kind": "program", "name": "uses my push", "skills": [press],
               "root": {"skill": "press_mine"}}  # fmt: skip
    assert api.post(f"{API}/programs", json=program).status_code == 201
    blocked = api.delete(f"{API}/skills/my_push")
    assert blocked.status_code == 409
    assert "skill 'my_push_2'" in blocked.json()["detail"]
    assert "program 'uses my push'" in blocked.json()["detail"]
    assert api.delete(f"{API}/skills/my_push_2").status_code == 204
    assert api.delete(f"{API}/programs/uses my push").status_code == 204
    assert api.delete(f"{API}/skills/my_push").status_code == 204
    assert api.get(f"{API}/skills/my_push").status_code == 404
    assert api.delete(f"{API}/skills/my_push").status_code == 404


def test_user_skills_survive_a_restart(api: TestClient, data_dir: Path) -> None:
    api.put(f"{API}/skills/kept_skill", json={**GENTLE, "name": "kept_skill"})
    with data_client(data_dir) as again:
        assert again.get(f"{API}/skills/kept_skill").json()["values"]["speed"] == 0.01
