"""The workbench page in headless Chromium against a real server: a new user builds "move into
contact, then push 20 N" from the palette, saves it, runs it on the UR5 and watches the band;
a bad value is shown at its field; the runs page; the layout at two screen sizes; a controller
synthesized and applied; an identification while the excitation runs; a one-cell sweep and the
list of the server's sweeps; a run ended by the e-stop.

The journey's steps share one page and run in file order; each step writes a screenshot to
tests/artifacts/browser/.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

import pytest
import yaml
from playwright.sync_api import Browser, Page, expect, sync_playwright

from controlcore.skills.document import ProgramDocument
from tests.browser_support import ARTIFACTS, Workbench, chromium_path, serve
from tests.test_serve import ROOT

TIMEOUT_MS = 30_000
# a velocity model like the UR5's servo (8 Hz, damping 0.6, with its delay as a real pole)
UR5_MODEL = {"pairs": [[-23.8, 39.4]], "reals": [-60.2], "b": [-94.5, 14.1, 109.6], "d": 0.0}
ONE_CELL_SWEEP = {
    "kind": "sweep", "name": "one cell",
    "program": {"name": "press_on_plate", "overrides": {"press_and_hold": {"seconds": 0.5}}},
    "grid": {"robots": ["ur5"], "stiffness": [10800.0],
             "variants": {"ppc": {"push": {"controller": "ppc"}}}},
    "max_time": 15.0,
}  # fmt: skip


@pytest.fixture(scope="module")
def bench(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Workbench]:
    with serve(tmp_path_factory.mktemp("data")) as workbench:
        yield workbench


@pytest.fixture(scope="module")
def browser() -> Iterator[Browser]:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=chromium_path(), args=["--no-sandbox"])
        yield browser
        browser.close()


@pytest.fixture(scope="module")
def page(browser: Browser, bench: Workbench) -> Iterator[Page]:
    page = browser.new_page(viewport={"width": 1280, "height": 800})
    page.set_default_timeout(TIMEOUT_MS)
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(bench.page_url())
    page.wait_for_selector("body[data-ready=true]")
    yield page
    page.close()
    assert not errors, f"the page raised: {errors}"


def shot(page: Page, name: str) -> Path:
    path = ARTIFACTS / f"{name}.png"
    page.screenshot(path=str(path))
    return path


def points(page: Page, canvas: str) -> int:
    return int(page.get_attribute(f"#{canvas}", "data-points") or "0")


def test_the_token_leaves_the_address_bar(page: Page, bench: Workbench) -> None:
    assert bench.login_url, "taskbench serve printed no login address"
    assert "token=" not in page.url
    assert page.evaluate("sessionStorage.getItem('taskbench.token')") == bench.token()


def test_without_a_token_the_login_form_asks_for_one(browser: Browser, bench: Workbench) -> None:
    assert bench.login_url, "taskbench serve printed no login address"
    page = browser.new_page(viewport={"width": 1280, "height": 800})
    page.goto(f"{bench.url}/")
    expect(page.locator("#login")).to_be_visible()
    page.fill("#login-token", "not-a-token")
    page.click("#login-form button[type=submit]")
    expect(page.locator("#login-message")).to_contain_text("not accepted")
    shot(page, "00-login-refused")
    page.fill("#login-token", bench.token() or "")
    page.click("#login-form button[type=submit]")
    page.wait_for_selector("body[data-ready=true]")
    expect(page.locator("#connection")).to_have_attribute("data-state", "open")
    page.click("#logout")
    expect(page.locator("#login")).to_be_visible()
    page.close()


def test_a_new_user_builds_move_into_contact_then_push(page: Page) -> None:
    shot(page, "01-opened")
    root = page.locator(".tree-row").first
    # drag and drop from the palette onto the root sequence
    page.drag_and_drop(".palette-item[data-item=move_into_contact]", ".tree-row >> nth=0")
    contact = page.locator(".tree-row[data-skill=move_into_contact]")
    expect(contact).to_have_count(1)
    contact.click()
    page.select_option("[data-field=direction] select", "-z")
    # the keyboard/button alternative: select the sequence, press + on the palette item
    root.click()
    page.click(".palette-item[data-item=push_and_hold] button.add")
    push = page.locator(".tree-row[data-skill=push]")
    expect(push).to_have_count(1)
    push.click()
    page.fill("[data-field=force] input", "20")
    page.locator(".tree-row[data-skill=concurrency]").click()
    page.fill("[data-field='monitors.0.seconds'] input", "5")
    page.fill("#program-name", "press 20 N")
    expect(push.locator(".tree-summary")).to_contain_text("20 N")
    # the tree: sequence [move into contact, concurrency [push P0, hold pose P1]]
    rows = page.locator(".tree-row")
    expect(rows).to_have_count(5)
    skills = [rows.nth(i).get_attribute("data-skill") for i in range(5)]
    assert skills == ["sequence", "move_into_contact", "concurrency", "push", "hold_pose"]
    assert page.locator(".tree-row[data-skill=hold_pose] .badge.priority").inner_text() == "P1"
    shot(page, "02-built")


def test_a_model_error_monitor_shows_its_fields(page: Page) -> None:
    page.locator(".tree-row[data-skill=concurrency]").click()
    monitors = page.locator("fieldset.monitors .monitor")
    expect(monitors).to_have_count(1)
    page.click("fieldset.monitors > button.small")
    expect(monitors).to_have_count(2)
    monitors.nth(1).locator("select[aria-label='monitor kind']").select_option("model_error_below")
    added = page.locator("fieldset.monitors .monitor").nth(1)
    fields = added.locator("[data-field]").evaluate_all("rows => rows.map(r => r.dataset.field)")
    assert fields == ["monitors.1.model", "monitors.1.threshold"]
    added.locator("[data-field='monitors.1.model'] input").fill("z")
    added.locator("[data-field='monitors.1.threshold'] input").fill("0.001")
    added.get_by_role("button", name="Remove monitor").click()
    expect(monitors).to_have_count(1)
    expect(page.locator("[data-field='monitors.0.seconds'] input")).to_have_value("5")


def test_the_program_is_saved_under_its_name(page: Page, bench: Workbench) -> None:
    page.click("#program-save")
    page.wait_for_selector("body[data-saved='press 20 N']")
    stored = bench.api("/programs")
    assert isinstance(stored, list) and any(p["name"] == "press 20 N" for p in stored)
    # the pressing part as a new skill of the library, offered in the palette
    page.locator(".tree-row[data-skill=concurrency]").click()
    page.once("dialog", lambda dialog: dialog.accept("press_for_a_while"))
    page.click("#program-prototype")
    expect(page.locator(".palette-item[data-item=press_for_a_while]")).to_have_count(1)
    skill = bench.api("/skills/press_for_a_while")
    assert isinstance(skill, dict) and skill["builtin"] is False and skill["kind"] == "concurrency"
    shot(page, "03-saved")


def test_the_program_runs_on_the_ur5_and_the_band_plot_follows(
    page: Page, bench: Workbench
) -> None:
    assert page.locator("#robot").inner_text().startswith("UR5")
    before = points(page, "plot-band")
    page.click("#run-start")
    # the active skill is highlighted in the tree while the tool moves down
    page.wait_for_selector(".tree-row.current[data-skill=move_into_contact]")
    shot(page, "04-moving")
    page.wait_for_function("document.querySelector('#plot-band').dataset.points > 5")
    first = points(page, "plot-band")
    page.wait_for_function(f"document.querySelector('#plot-band').dataset.points > {first + 5}")
    assert points(page, "plot-band") > first > before
    assert points(page, "plot-force") > 0
    shot(page, "05-pressing")
    expect(page.locator("#run-status")).to_have_attribute(
        "data-status", "succeeded", timeout=TIMEOUT_MS
    )
    log = page.locator("#event-log")
    expect(log).to_contain_text("run succeeded")
    expect(log).to_contain_text("fired “contact”")
    expect(log).to_contain_text("fired “held”")
    run = bench.api(f"/runs/{page.get_attribute('#run-status', 'data-run')}")
    assert isinstance(run, dict)
    assert run["status"] == "succeeded" and run["program"]["name"] == "press 20 N"
    expect(page.locator(".tree-row.current")).to_have_count(0)
    shot(page, "06-succeeded")


def test_the_runs_page_lists_the_run_with_its_record(page: Page, bench: Workbench) -> None:
    page.click("#tab-runs")
    row = page.locator("#runs-table tr", has_text="press 20 N").first
    expect(row).to_contain_text("succeeded")
    row.click()
    detail = page.locator("#run-detail")
    expect(detail).to_contain_text("PPC safeguard activations")
    run = bench.api(f"/runs/{page.get_attribute('#run-status', 'data-run')}")
    assert isinstance(run, dict)
    activations = len(run["force_events"])
    expect(page.locator("#plot-run-safeguards")).to_have_attribute("data-points", str(activations))
    with page.expect_download() as download:
        page.click("[data-download=csv]")
    header = Path(download.value.path()).read_text().splitlines()[0].split(",")
    assert "t" in header and "wrench_fz" in header
    expect(page.locator("#plot-run-recording")).not_to_have_attribute("data-points", "0")
    shot(page, "07-runs")
    page.click("#tab-workbench")


def test_a_value_out_of_range_is_shown_at_its_field(page: Page) -> None:
    page.locator(".tree-row[data-skill=push]").click()
    page.fill("[data-field=force] input", "500")
    page.click("#run-start")
    field = page.locator("[data-field=force]")
    expect(field).to_have_class("field invalid")
    expect(field.locator(".field-error")).to_contain_text("above the maximum 150")
    expect(page.locator(".tree-row[data-skill=push] .marker.error")).to_have_count(1)
    shot(page, "08-out-of-range")


def test_a_missing_required_value_is_shown_at_its_field(page: Page) -> None:
    page.fill("[data-field=force] input", "")
    page.click("#run-start")
    field = page.locator("[data-field=force]")
    expect(field.locator(".field-error")).to_contain_text("required parameter")
    assert page.locator("#run-status").get_attribute("data-status") == "succeeded"  # no new run
    shot(page, "09-missing")


@pytest.mark.parametrize("size", [(1280, 800), (1920, 1080)])
def test_the_panes_do_not_overlap(
    browser: Browser, bench: Workbench, size: tuple[int, int]
) -> None:
    width, height = size
    page = browser.new_page(viewport={"width": width, "height": height})
    page.goto(bench.page_url())
    page.wait_for_selector("body[data-ready=true]")
    boxes = page.eval_on_selector_all(
        "#view-workbench > .pane, header.topbar",
        "els => els.map(e => { const r = e.getBoundingClientRect();"
        " return [r.left, r.top, r.right, r.bottom]; })",
    )
    assert len(boxes) == 6
    for i, a in enumerate(boxes):
        assert a[0] >= 0 and a[1] >= 0 and a[2] <= width and a[3] <= height, a
        for b in boxes[i + 1 :]:
            overlap = min(a[2], b[2]) - max(a[0], b[0]), min(a[3], b[3]) - max(a[1], b[1])
            assert overlap[0] <= 0 or overlap[1] <= 0, (a, b)
    status = bench.api("/status")
    assert isinstance(status, dict)
    assert page.get_attribute("#viewer", "src") == f"{status['viewer_url']}/"
    shot(page, f"10-layout-{width}x{height}")
    page.close()


def test_a_yaml_program_imports_into_the_tree_and_exports_again(page: Page) -> None:
    example = ROOT / "skill_library" / "programs" / "press_on_plate.yaml"
    page.set_input_files("#program-import", str(example))
    expect(page.locator("#program-name")).to_have_value("press on plate")
    skills = page.locator(".tree-row").evaluate_all("rows => rows.map(r => r.dataset.skill)")
    assert skills == ["sequence", "move_to", "move_into_contact", "press_and_hold"]
    # press_and_hold has parameters of its own: it stays a skill of the program, in the palette
    expect(page.locator(".palette-item[data-item=press_and_hold]")).to_have_count(1)
    with page.expect_download() as download:
        page.click("#program-export")
    exported = yaml.safe_load(Path(download.value.path()).read_text())
    original = yaml.safe_load(example.read_text())
    document = ProgramDocument.model_validate(exported)
    assert document.name == original["name"] and document.timeout == original["timeout"]
    by_name = {s.name: s for s in document.skills}
    assert set(by_name) == {"press_on_plate", "press_and_hold"}
    root_children = by_name[document.root.skill].children or []
    assert [c.skill for c in root_children] == ["move_to", "move_into_contact", "press_and_hold"]
    assert root_children[2].values == {"force": 10.0}


def test_a_controller_is_synthesized_from_a_model_and_applied(page: Page) -> None:
    page.click(".subtabs button[data-panel=synthesis]")
    page.select_option("#synth-source", "model")
    page.fill("#synth-model", json.dumps(UR5_MODEL))
    page.click("#synth-start")
    state = page.locator("#synth-state")
    expect(state).to_have_attribute("data-state", "succeeded", timeout=60_000)
    page.wait_for_function("document.querySelector('#plot-step').dataset.points > 20")
    assert page.locator("#synth-steps li.feasible").count() >= 1
    expect(page.locator("#synth-result")).to_contain_text("acceptance passed")
    page.fill("#synth-apply-name", "z_arf")
    page.click("#synth-apply")
    expect(page.locator("#synth-usage")).to_contain_text("arf: z_arf")
    shot(page, "11-synthesis")


def test_the_model_error_of_an_identification_grows_while_the_excitation_runs(
    page: Page, bench: Workbench
) -> None:
    page.click(".subtabs button[data-panel=identification]")
    page.fill("#ident-watch", "excite_z")
    page.click("#ident-start")
    expect(page.locator("#ident-facts")).to_have_attribute("data-state", "running")
    page.set_input_files("#program-import", str(ROOT / "skill_library/programs/excite_z.yaml"))
    expect(page.locator("#program-name")).to_have_value("excite z")
    page.click("#run-start")
    page.wait_for_function("document.querySelector('#plot-model-error').dataset.points > 2")
    first = points(page, "plot-model-error")
    page.wait_for_function(
        f"document.querySelector('#plot-model-error').dataset.points > {first + 3}"
    )
    assert points(page, "plot-poles") == 3  # one pole pair and one real pole
    assert int(page.get_attribute("#plot-poles", "data-trail") or "0") > 0
    assert points(page, "plot-p-norm") >= points(page, "plot-model-error")
    shot(page, "12-identification")
    page.click("#run-stop")
    page.click("#ident-stop")
    expect(page.locator("#ident-facts")).to_have_attribute("data-state", "stopped")
    listed = bench.api("/identifications")
    assert isinstance(listed, list) and listed[-1]["state"] == "stopped"
    # the stopped identification is offered as the source of a synthesis
    page.click(".subtabs button[data-panel=synthesis]")
    expect(page.locator("#synth-source-ident")).to_contain_text(listed[-1]["id"])
    page.click(".subtabs button[data-panel=plots]")


def test_a_sweep_runs_and_its_report_shows_the_cell(page: Page) -> None:
    page.click("#tab-sweeps")
    page.fill("#sweep-spec", yaml.safe_dump(ONE_CELL_SWEEP, sort_keys=False))
    page.click("#sweep-start")
    entry = page.locator("#sweep-list li[data-sweep]").first
    expect(entry).to_have_attribute("data-state", "finished", timeout=60_000)
    expect(entry.locator("progress")).to_have_attribute("value", "1")
    table = page.locator(".sweep-table[data-variant=ppc] table")
    expect(table).to_be_visible()
    cell = table.locator("td.cell[data-robot=ur5]")
    expect(cell).to_have_count(1)
    value = cell.inner_text()
    assert value.replace("*", "").replace(".", "").isdigit(), value  # a settle time [s]
    cell.click()
    detail = page.locator("#sweep-detail")
    expect(detail).to_contain_text("ur5 · ppc · plate 10,800 N/m")
    expect(detail).to_contain_text("no recording")
    shot(page, "13-sweep")
    page.select_option("#sweep-metric", "peak_force")
    expect(page.locator("#sweep-tables")).to_contain_text("peak_force [N]")
    page.click("#tab-workbench")


def test_a_sweep_started_over_rest_is_listed_on_the_sweeps_tab(
    browser: Browser, bench: Workbench
) -> None:
    started = bench.api("/sweeps", {**ONE_CELL_SWEEP, "name": "started over rest"})
    assert isinstance(started, dict)
    page = browser.new_page(viewport={"width": 1280, "height": 800})
    page.goto(bench.page_url())
    page.wait_for_selector("body[data-ready=true]")
    page.click("#tab-sweeps")
    entry = page.locator(f"#sweep-list li[data-sweep='{started['id']}']")
    expect(entry).to_contain_text("started over rest")
    listed = bench.api("/sweeps")
    assert isinstance(listed, list)
    expect(page.locator("#sweep-list li[data-sweep]")).to_have_count(len(listed))
    shot(page, "14-sweep-list")
    page.close()


def test_a_run_ended_by_the_estop_faults_and_enables_run_again(
    page: Page, bench: Workbench
) -> None:
    page.set_input_files("#program-import", str(ROOT / "skill_library/programs/excite_z.yaml"))
    expect(page.locator("#program-name")).to_have_value("excite z")
    page.click("#run-start")
    status = page.locator("#run-status")
    expect(status).to_have_attribute("data-status", "running")
    expect(page.locator("#run-stop")).to_be_enabled()
    expect(page.locator("#run-start")).to_be_disabled()
    page.click("#estop")
    expect(status).to_have_attribute("data-status", "faulted")
    expect(page.locator("#run-stop")).to_be_disabled()
    expect(page.locator("#run-start")).to_be_enabled()
    ended = page.locator("#event-log li[data-kind=fault]", has_text="run faulted")
    expect(ended).to_have_count(1)
    run = bench.api(f"/runs/{status.get_attribute('data-run')}")
    assert isinstance(run, dict) and run["status"] == "faulted"
    shot(page, "15-estop")
    page.click("#estop-reset")
    expect(page.locator("#message")).to_contain_text("E-stop released")
    safety = bench.api("/safety")
    assert isinstance(safety, dict) and safety["estop_engaged"] is False
