"""The Zylon arm in the console (server side): ghost target, gauges for (25)/(46)/V, live plots."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator

import pytest
import viser
from console.ws_client import watching

from cdm_console.console.app import ConsoleApp
from cdm_console.console.ghost import GhostRobot
from cdm_console.kits.zylon_6dof import KIT
from cdm_console.model.zylon.description import ROBOT_DIR


def _wait(condition: Callable[[], object], timeout_s: float = 30.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        assert time.monotonic() < deadline, "condition not reached in time"
        time.sleep(0.02)


def test_ghost_is_hidden_until_a_pose_arrives() -> None:
    server = viser.ViserServer(port=0, verbose=False)
    try:
        ghost = GhostRobot(server, ROBOT_DIR / "zylon_6dof.urdf")
        assert not ghost.visible
        ghost.draw({"joint_1": 0.3, "joint_4": -0.2})
        assert ghost.visible
        ghost.draw(None)
        assert not ghost.visible
        ghost.remove()
    finally:
        server.stop()


def test_snapshot_carries_the_target_as_ghost_and_the_condition_gauges() -> None:
    sim = KIT.build("random_steps", "full_state", overrides={"expert_gains": True, "kp1_3": 0.0})
    sim.step()
    snap = sim.snapshot()
    assert snap.ghost_joint_angles_rad == {f"joint_{j + 1}": float(sim.target.q[j]) for j in range(6)}
    g25, g46, g_v = snap.gauges
    assert g25.low == pytest.approx(sim.alpha) and g25.value == pytest.approx(sim.check.lambda_min_g2)
    assert g25.low <= g25.value <= g25.high  # (25) holds
    assert g46.value == pytest.approx(abs(KIT.build("random_steps", "full_state").gains.kp1[2]))
    assert not g46.low <= g46.value <= g46.high  # (46) broken at joint 3
    assert g_v.high == sim.params["v_tolerance"]


@pytest.fixture
def app() -> Iterator[ConsoleApp]:
    console = ConsoleApp("zylon_6dof", port=0, apply_interval_s=0.05, start_paused=True).start()
    with watching(console):  # a tab: the console draws for open tabs only
        yield console
    console.stop()


def test_console_shows_the_arm_its_ghost_and_the_three_plots(app: ConsoleApp) -> None:
    for _ in range(200):
        app.runtime.step_once()
    _wait(lambda: app.scene is not None and app.scene.frames_drawn > 0 and app.charts.plots is not None)
    _wait(lambda: app.scene._ghost.visible)
    titles = [spec.title for spec in KIT.build("random_steps", "full_state").plot_specs()]
    assert titles == ["Joint error q_e", "Cable strain error σ_e1", "Lyapunov function V (eq. 20)"]
    assert len(app.charts.plots.handles) == 3
