"""Programs over REST: built-ins, CRUD, YAML import and export, validation paths."""

from __future__ import annotations

import pytest
import yaml
from fastapi.testclient import TestClient

from tests.data_client import API, press_part

WAIT = {"name": "wait_a_bit", "kind": "concurrency", "children": [{"skill": "hold_pose"}],
        "monitors": [{"kind": "duration", "event": "waited", "seconds": "$seconds"}],
        "parameters": {"seconds": {"type": "number", "unit": "s", "default": 0.2,
                                   "minimum": 0.0, "maximum": 5.0}},
        "ends_on": ["waited"]}  # fmt: skip
PROGRAM = {"kind": "program", "name": "wait here", "skills": [WAIT],
           "root": {"skill": "wait_a_bit"}}  # fmt: skip


def test_the_examples_are_read_only_builtins_with_their_parameters(api: TestClient) -> None:
    programs = {p["name"]: p for p in api.get(f"{API}/programs").json()}
    press = programs["press on plate"]
    assert press["builtin"] and press["revision"] == 0
    assert programs["approach plate"]["parameters"] == {}  # a move-to has none
    assert api.put(f"{API}/programs/press on plate", json=press["program"]).status_code == 403
    assert api.delete(f"{API}/programs/press on plate").status_code == 403
    assert api.post(f"{API}/programs", json=press["program"]).status_code == 409


def test_a_program_is_created_read_replaced_and_deleted(api: TestClient) -> None:
    created = api.post(f"{API}/programs", json=PROGRAM)
    assert created.status_code == 201, created.text
    assert created.json()["revision"] == 1 and not created.json()["builtin"]
    assert created.json()["parameters"]["seconds"]["default"] == 0.2
    assert api.post(f"{API}/programs", json=PROGRAM).status_code == 409
    changed = {**PROGRAM, "description": "second version"}
    replaced = api.put(f"{API}/programs/wait here", json=changed)
    assert replaced.status_code == 200 and replaced.json()["revision"] == 2
    got = api.get(f"{API}/programs/wait here").json()
    assert got["program"]["description"] == "second version"
    assert got["created_at"] <= got["updated_at"]
    assert api.delete(f"{API}/programs/wait here").status_code == 204
    assert api.get(f"{API}/programs/wait here").status_code == 404
    assert api.delete(f"{API}/programs/wait here").status_code == 404


def test_put_creates_a_new_program_and_refuses_another_name(api: TestClient) -> None:
    doc = {**PROGRAM, "name": "made by put"}
    assert api.put(f"{API}/programs/made by put", json=doc).status_code == 201
    response = api.put(f"{API}/programs/other name", json=doc)
    assert response.status_code == 422 and response.json()["detail"][0]["loc"] == ["body", "name"]


def test_yaml_round_trip(api: TestClient) -> None:
    text = yaml.safe_dump({**PROGRAM, "name": "from yaml"})
    response = api.post(f"{API}/programs", content=text,
                           headers={"content-type": "application/yaml"})  # fmt: skip
    assert response.status_code == 201, response.text
    exported = api.get(f"{API}/programs/from yaml.yaml")
    assert exported.status_code == 200 and exported.headers["content-type"].startswith(
        "application/yaml"
    )
    data = yaml.safe_load(exported.text)
    assert data["kind"] == "program" and data["root"] == {"skill": "wait_a_bit"}
    assert api.get(f"{API}/programs/from yaml", params={"format": "yaml"}).text == exported.text
    again = api.put(f"{API}/programs/from yaml", content=exported.text,
                       headers={"content-type": "application/yaml"})  # fmt: skip
    assert again.status_code == 200 and again.json()["program"] == response.json()["program"]


def test_a_builtin_exports_as_yaml_that_imports_as_the_same_program(api: TestClient) -> None:
    text = api.get(f"{API}/programs/press on plate.yaml").text
    data = yaml.safe_load(text)
    data["name"] = "my press"
    response = api.post(f"{API}/programs", content=yaml.safe_dump(data),
                           headers={"content-type": "application/yaml"})  # fmt: skip
    assert response.status_code == 201
    builtin = api.get(f"{API}/programs/press on plate").json()["program"]
    assert response.json()["program"] == {**builtin, "name": "my press"}


@pytest.mark.parametrize(
    ("body", "loc"),
    [
        ({**PROGRAM, "root": {"skill": "wait_a_bit", "values": {"seconds": 99}}},
         ["body", "root", "values", "seconds"]),
        ({**PROGRAM, "root": {"skil": "wait_a_bit"}}, ["body", "root", "skil"]),
        ({**PROGRAM, "root": {"skill": "nope"}}, ["body", "root", "skill"]),
        ({**PROGRAM, "name": "a/b"}, ["body", "name"]),
        ({"kind": "move_to", "target": {"position": [5.0, 0.0, 0.2]}},
         ["body", "target", "position"]),
        ({"kind": "move_to", "target": {"position": [50, 0, 0.2]}},
         ["body", "target", "position", 0]),
    ],
)  # fmt: skip
def test_an_invalid_program_is_refused_naming_the_field(
    api: TestClient, body: dict[str, object], loc: list[object]
) -> None:
    response = api.post(f"{API}/programs", json=body)
    assert response.status_code == 422, response.text
    assert loc in [e["loc"] for e in response.json()["detail"]]


def test_unreadable_yaml_is_a_422(api: TestClient) -> None:
    response = api.post(f"{API}/programs", content="root: [unclosed",
                           headers={"content-type": "application/yaml"})  # fmt: skip
    assert response.status_code == 422 and "not valid YAML" in response.json()["detail"][0]["msg"]


def test_validate_reports_the_paths_a_run_request_gets(api: TestClient) -> None:
    bad = {"program": {**PROGRAM, "root": {"skill": "wait_a_bit", "values": {"seconds": -1}}}}
    result = api.post(f"{API}/programs/validate", json=bad).json()
    run = api.post(f"{API}/runs", json=bad)
    assert result["valid"] is False and run.status_code == 422
    assert result["errors"][0]["loc"] == run.json()["detail"][0]["loc"]
    assert result["errors"][0]["loc"] == ["body", "program", "root", "values", "seconds"]
    typo = {"program": {**PROGRAM, "root": {"skil": "x"}}}
    result = api.post(f"{API}/programs/validate", json=typo).json()
    assert ["body", "program", "root", "skil"] in [e["loc"] for e in result["errors"]]
    assert ["body", "program", "root", "skil"] in [
        e["loc"] for e in api.post(f"{API}/runs", json=typo).json()["detail"]
    ]
    quick = {"program": {"kind": "move_to", "target": {"position": [0.4, 0.0]}}}
    result = api.post(f"{API}/programs/validate", json=quick).json()
    run_locs = [e["loc"] for e in api.post(f"{API}/runs", json=quick).json()["detail"]]
    assert [e["loc"] for e in result["errors"]] == run_locs
    assert run_locs[0][:4] == ["body", "program", "target", "position"]
    stored = api.post(f"{API}/programs", json=press_part())
    assert stored.json()["parameters"]["force"]["unit"] == "N"
    override = {"program_name": "press part", "parameters": {"forse": 3.0}}
    result = api.post(f"{API}/programs/validate", json=override).json()
    assert result["errors"][0]["loc"] == ["body", "parameters", "forse"]
    assert "its parameters: force, seconds" in result["errors"][0]["msg"]
    ok = {"program_name": "press part", "parameters": {"force": 12.0}}
    assert api.post(f"{API}/programs/validate", json=ok).json() == {"valid": True, "errors": []}


def test_the_openapi_document_lists_both_program_formats(api: TestClient) -> None:
    paths = api.get("/openapi.json").json()["paths"]
    content = paths["/api/v1/programs"]["post"]["requestBody"]["content"]
    assert {"application/json", "application/yaml"} <= set(content)
    assert paths["/api/v1/programs/{name}"]["put"]["description"]
