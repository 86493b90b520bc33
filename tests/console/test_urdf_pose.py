"""The closed-form URDF pose (console/urdf_pose.py) puts every joint frame where viser's update_cfg puts it."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
import viser
from viser.extras import ViserUrdf

from cdm_console.console.urdf_pose import UrdfPose
from cdm_console.console.viser_hooks import urdf_joint_frames

ROOT = Path(__file__).resolve().parents[2]
URDFS = sorted([*ROOT.glob("robots/*/*.urdf"), *ROOT.glob("examples/*/src/*/robot/*.urdf"),
                ROOT / "tests/console/data/pendulum.urdf"])


@pytest.fixture(scope="module")
def server() -> Iterator[viser.ViserServer]:
    served = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
    yield served
    served.stop()


def poses(urdf: ViserUrdf) -> list[tuple[np.ndarray, np.ndarray]]:
    """Each joint frame's (wxyz, position) as the server holds it."""
    return [(frame.wxyz.copy(), frame.position.copy()) for frame in urdf_joint_frames(urdf)[1]]


@pytest.mark.parametrize("path", URDFS, ids=lambda p: p.stem)
def test_every_frame_is_posed_as_viser_poses_it(server: viser.ViserServer, path: Path) -> None:
    reference = ViserUrdf(server, path, root_node_name=f"/reference_{path.stem}")
    posed = ViserUrdf(server, path, root_node_name=f"/posed_{path.stem}")
    pose = UrdfPose(posed)
    rng = np.random.default_rng(7)
    n = len(reference.get_actuated_joint_names())
    assert n >= 1
    for cfg in [np.zeros(n), *rng.uniform(-3.0, 3.0, size=(20, n))]:
        reference.update_cfg(cfg)
        pose.update(cfg)
        for (w_ref, p_ref), (w, p) in zip(poses(reference), poses(posed), strict=True):
            assert min(np.abs(w - w_ref).max(), np.abs(w + w_ref).max()) < 1e-12  # q and -q: one rotation
            assert np.abs(p - p_ref).max() < 1e-12


def test_a_robot_standing_still_sends_nothing(server: viser.ViserServer, monkeypatch: pytest.MonkeyPatch) -> None:
    urdf = ViserUrdf(server, ROOT / "robots/lims_elbow/lims_elbow.urdf", root_node_name="/still")
    pose = UrdfPose(urdf)
    pose.update([0.3])
    sent: list[object] = []
    monkeypatch.setattr(server._websock_server, "queue_message", sent.append)
    pose.update([0.3])
    assert sent == []
    pose.update([0.31])
    assert len(sent) == 2  # the two elbow joints turn (elbow_2 mimics elbow_1); the tip's fixed joint not
