"""Benchmark yardstick: an independent plain-Python/numpy simulation of the LIMS elbow's Exp 1.

Not used by any run. It is what a careful engineer would write in an afternoon with numpy and no
compiler: the Appendix's closed-form link dynamics (not Pinocchio), Hooke cables with slack, the
drive's position loop and classic RK4 at 10 kHz, the proposed controller (eqs. 8, 9, 11, 19 with
the sliding-mode differentiator) at 1 kHz, one recorded row per tick. `cdm-console bench` times
its loop and its whole process beside the console's own, on the same numbers from robot.yaml.

    python -m cdm_console.bench.reference [ROBOT_FILE]   # prints one JSON line
"""

from __future__ import annotations

import json
import math
import sys
import time
from pathlib import Path

import numpy as np

from cdm_console.model.lims.description import LimsDescription, load_lims_description

ROBOT_FILE = Path(__file__).resolve().parents[2] / "robots" / "lims_elbow" / "robot.yaml"
G0 = 9.81


def rk4_step(accelerations: object, x: tuple[float, float, float, float], u: float,
             h: float) -> tuple[float, float, float, float]:
    """One classic RK4 step of (theta, dtheta, q, dq) under `accelerations(theta, dtheta, q, dq, u)`."""
    th, dth, q, dq = x
    a1, b1 = accelerations(th, dth, q, dq, u)  # type: ignore[operator]
    a2, b2 = accelerations(th + 0.5 * h * dth, dth + 0.5 * h * a1, q + 0.5 * h * dq, dq + 0.5 * h * b1, u)  # type: ignore[operator]
    v2, w2 = dth + 0.5 * h * a1, dq + 0.5 * h * b1
    a3, b3 = accelerations(th + 0.5 * h * v2, dth + 0.5 * h * a2, q + 0.5 * h * w2, dq + 0.5 * h * b2, u)  # type: ignore[operator]
    v3, w3 = dth + 0.5 * h * a2, dq + 0.5 * h * b2
    a4, b4 = accelerations(th + h * v3, dth + h * a3, q + h * w3, dq + h * b3, u)  # type: ignore[operator]
    v4, w4 = dth + h * a3, dq + h * b3
    return (th + h / 6.0 * (dth + 2.0 * (v2 + v3) + v4), dth + h / 6.0 * (a1 + 2.0 * (a2 + a3) + a4),
            q + h / 6.0 * (dq + 2.0 * (w2 + w3) + w4), dq + h / 6.0 * (b1 + 2.0 * (b2 + b3) + b4))


def exp1_loop(d: LimsDescription, load_kg: float = 0.0) -> dict[str, float]:
    """Run Exp 1 (cosine ramp) with the proposed controller's preset; returns the loop's wall time and MAE."""
    exp = d.experiments["exp1"]["set"]
    gains = d.controller_presets["proposed"]["values"]
    truth = d.truth
    # The link with the load at the tip as one body (true plant), and the nominal one (controller).
    m0, e0, j0 = d.link.mass_kg, d.link.com_distance_m, d.link.inertia_com_kgm2
    m = m0 + load_kg
    e = (m0 * e0 + load_kg * d.tip_distance_m) / m
    jc = j0 + m0 * (e0 - e) ** 2 + load_kg * (d.tip_distance_m - e) ** 2
    h, rho, k, fp, jr, b0 = d.h_m, d.rho_m, d.stiffness_n_per_m, d.pretension_n, d.drum_inertia_kgm2, truth["damping"]
    amp = (1.0 + truth["true_fkin_scale"]) * 2.0 * d.n_segments * d.d_m / rho
    off, rip = truth["true_fkin_offset"] / rho, truth["true_fkin_ripple"] / rho
    ideal = 2.0 * d.n_segments * d.d_m / rho

    jc_total, hme, mg = jc + m * (0.25 * h * h + e * e), m * h * e, m * G0
    root_half, sin, cos = math.sqrt(0.5), math.sin, math.cos

    def accelerations(th: float, dth: float, q: float, dq: float, u: float) -> tuple[float, float]:
        # Two transcendentals per call: every angle below is built from sin, cos(theta/2).
        sh, ch = sin(0.5 * th), cos(0.5 * th)
        s1, c1 = 2.0 * sh * ch, ch * ch - sh * sh
        s_half, c_half = root_half * (sh + ch), root_half * (ch - sh)  # of (theta + pi/2) / 2
        inertia = jc_total + hme * c_half
        bias = -0.25 * hme * s_half * dth * dth - mg * (e * c1 + 0.5 * h * s_half)
        fk = amp * sh + off + rip * (3.0 * s1 - 4.0 * s1 * s1 * s1)
        dfk = 0.5 * amp * ch + 3.0 * rip * (4.0 * c1 * c1 * c1 - 3.0 * c1)
        stretch = k * rho * (q - fk)
        f1, f2 = fp + stretch, fp - stretch
        diff = (f1 if f1 > 0.0 else 0.0) - (f2 if f2 > 0.0 else 0.0)
        return (rho * dfk * diff - b0 * dth - bias) / inertia, (u - rho * diff) / jr

    dt, drive_dt = 1.0 / d.joint_loop_hz, 1.0 / d.drive_hz
    substeps = round(d.plant_hz / d.drive_hz)
    ticks = round(float(d.experiments["exp1"]["duration_s"]) / dt)
    offset, amplitude, ramp = math.radians(exp["offset_deg"]), math.radians(exp["amplitude_deg"]), exp["ramp_time_s"]
    tau_m, kbar = exp["tau_m"], gains["kbar"] * 1e3
    a_gain, b_gain, alpha = gains["A"], gains["B"], gains["alpha"]
    p_inv = np.array([1.0 / gains["P1"], 1.0 / gains["P2"], 1.0 / gains["P3"]])
    big_l = gains["L"]
    g_diff = (gains["lambda3"] * big_l**0.25, gains["lambda2"] * big_l**0.5, gains["lambda1"] * big_l**0.75,
              gains["lambda0"] * big_l)
    filter_tau = gains["qd_filter_ms"] * 1e-3
    nm, ne, njc = d.nominal_link.mass_kg, d.nominal_link.com_distance_m, d.nominal_link.inertia_com_kgm2
    p_hat = np.array([nm * ne, nm, nm * ne * ne + njc])
    # Static equilibrium on theta_d(0).
    th, dth, dq = offset, 0.0, 0.0
    half = 0.5 * (th + 0.5 * math.pi)
    gravity = -m * G0 * (e * math.cos(th) + 0.5 * h * math.sin(half))
    fk0 = amp * math.sin(0.5 * th) + off + rip * math.sin(3.0 * th)
    dfk0 = 0.5 * amp * math.cos(0.5 * th) + 3.0 * rip * math.cos(3.0 * th)
    q = fk0 + gravity / (rho * dfk0) / (2.0 * k) / rho
    z = None
    dq_filtered = 0.0
    record = np.zeros((ticks, 4))
    t = 0.0
    start, cpu_start = time.perf_counter(), time.process_time()
    for i in range(ticks):
        w = math.pi / ramp
        th_d = offset + amplitude * (1.0 - math.cos(w * t))
        dth_d = amplitude * w * math.sin(w * t)
        ddth_d = amplitude * w * w * math.cos(w * t)
        err, derr = th - th_d, dth - dth_d
        half = 0.5 * (th_d + 0.5 * math.pi)
        y = np.array([h * math.cos(half) * ddth_d - 0.25 * h * math.sin(half) * dth_d**2 - G0 * math.cos(th_d),
                      0.25 * h * h * ddth_d - 0.5 * G0 * h * math.sin(half), ddth_d])
        tau_r = -a_gain * err - b_gain * derr + float(y @ p_hat)
        sigma = min(tau_m, max(-tau_m, tau_r))
        psi = tau_r - sigma
        s = math.tanh(err)
        drive = (derr if derr * psi >= 0.0 else 0.0) + alpha * (s if s * psi >= 0.0 else 0.0)
        p_hat -= dt * p_inv * y * drive
        dl = -d.n_segments * d.d_m * math.cos(0.5 * th)
        q_d = sigma / (2.0 * kbar * -dl) / rho + ideal * math.sin(0.5 * th)
        if z is None:
            z = np.array([q_d, 0.0, 0.0, 0.0])
        ez = z[0] - q_d
        r, sgn = abs(ez) ** 0.25, math.copysign(1.0, ez) if ez != 0.0 else 0.0
        z = z + dt * np.array([-g_diff[0] * r**3 * sgn + z[1], -g_diff[1] * r * r * sgn + z[2],
                               -g_diff[2] * r * sgn + z[3], -g_diff[3] * sgn])
        dq_filtered += dt / (filter_tau + dt) * (z[1] - dq_filtered)
        u_ff = rho * 2.0 * d.nominal_stiffness_n_per_m * rho * (q - ideal * math.sin(0.5 * th)) + jr * z[2]
        record[i] = (t, th, th_d, sigma)
        t_command = t
        for _ in range(round(dt / drive_dt)):
            u = u_ff - gains["K1"] * (q - (q_d + dq_filtered * (t - t_command))) - gains["K2"] * (dq - dq_filtered)
            for _ in range(substeps):
                th, dth, q, dq = rk4_step(accelerations, (th, dth, q, dq), u, drive_dt / substeps)
            t += drive_dt
    loop, cpu = time.perf_counter() - start, time.process_time() - cpu_start
    mae = float(np.degrees(np.mean(np.abs(record[:, 1] - record[:, 2]))))
    return {"sim_s": ticks * dt, "loop_s": loop, "loop_cpu_s": cpu, "mae_deg": mae}


def main() -> None:
    """Print the reference's Exp 1 figures as one JSON line."""
    started = time.perf_counter()
    result = exp1_loop(load_lims_description(Path(sys.argv[1]) if len(sys.argv) > 1 else ROBOT_FILE))
    result["process_s_after_start"] = time.perf_counter() - started
    print(json.dumps(result))


if __name__ == "__main__":
    main()
