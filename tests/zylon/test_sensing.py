"""Sampled sensing: the law acts on quantised readings held over each plant step, not on the state."""

from __future__ import annotations

import math

import numpy as np

from cdm_console.kits.zylon_6dof import KIT
from cdm_console.sim.runner import run_to_end

SHORT = {"hold_s": 0.1, "steps": 2, "step_interval_s": 0.1, "last_interval_s": 0.1}


def test_the_law_reads_quantised_samples_and_holds_its_command() -> None:
    sim = KIT.build("random_steps", "full_state", overrides={**SHORT, "sensing": "sampled"})
    sim.step()
    record, n = sim.record(), sim.n
    step = 2 * math.pi / 2 ** sim.params["joint_encoder_bits"]
    q = np.array([record[f"measurement.q_{j + 1}"][-1] for j in range(n)])
    assert np.allclose(q / step, np.round(q / step), atol=1e-6)  # encoder readings, not the state
    assert not np.allclose(q, sim.x.q, atol=0.0)
    sigma1 = np.array([record[f"measurement.sigma1_{j + 1}"][-1] for j in range(n)])
    strain_step = sim.params["tension_resolution_n"] / sim.nominal.k1_n
    assert np.allclose(sigma1 / strain_step, np.round(sigma1 / strain_step), atol=1e-6)
    y = sim.integrator.last_measurement
    u = np.array([record[f"command.u_{j + 1}"][-1] for j in range(n)])
    assert np.array_equal(u, sim.law.command(y[:n], y[n:2 * n], y[2 * n:3 * n], y[3 * n:]))


def test_continuous_sensing_is_the_papers_exact_state() -> None:
    sim = KIT.build("random_steps", "full_state", overrides=SHORT)
    sim.step()
    record = sim.record()
    assert sim.integrator.sensors is None
    assert record["measurement.q_1"][-1] == sim.x.q[0]


def test_sampling_at_the_plant_step_destabilises_the_lightly_damped_cable_modes() -> None:
    """1 kHz sampling (plant_substeps 10): the hold and the differenced rate add ~1 ms of lag, which
    cancels the ~-8.6/s damping of the ~1000 rad/s closed-loop modes; the run diverges within 0.5 s."""
    sim = KIT.build("random_steps", "full_state", overrides={**SHORT, "hold_s": 1.0, "sensing": "sampled"})
    run_to_end(sim)
    assert not sim.health.ok and "diverged" in sim.health.reason and sim.t < 0.5
