"""Compiled core of `CableRouting.evaluate` (numba): the plant calls it at every integration step.

Same quantities and conventions as routing.py, written as plain loops over the attachment points.
"""

from __future__ import annotations

import math

import numpy as np

from cdm_console.jit import njit


@njit(cache=True, aot=("Tuple((f8[:,::1], f8[::1], f8[:,::1], f8[::1], f8[::1], f8[::1], f8[::1], f8[:,::1], "
                       "f8[:,::1]))(f8[:], f8[:], f8[:], i8[:,:], f8[:,:,:], f8[:,:], f8, f8, b1)",))
def evaluate_routing(q, qd, lengths, bodies, local, entry, mu, v_sat, paid_out):  # pragma: no cover - compiled
    """(points, segment lengths, G, contact angles, ratios, cable lengths, cable rates, cable G, J).

    `paid_out` True takes every sliding direction as +1 (the paper's L of eq. A2), else tanh(v / v_sat).
    """
    m, t = bodies.shape
    ns = m * (t - 1)
    ox = np.zeros(4)
    oy = np.zeros(4)
    ang = np.zeros(4)
    ang[1] = q[0]
    ang[2] = q[0] + q[1]
    ang[3] = ang[2] + q[2]
    ox[2] = lengths[0] * math.cos(ang[1])
    oy[2] = lengths[0] * math.sin(ang[1])
    ox[3] = ox[2] + lengths[1] * math.cos(ang[2])
    oy[3] = oy[2] + lengths[1] * math.sin(ang[2])
    cos_b = np.empty(4)  # each body's rotation, once (every point on it shares it)
    sin_b = np.empty(4)
    for b in range(4):
        cos_b[b], sin_b[b] = math.cos(ang[b]), math.sin(ang[b])
    pts = np.empty((m * t, 2))
    for i in range(m):
        for j in range(t):
            b = bodies[i, j]
            c, s = cos_b[b], sin_b[b]
            lx, ly = local[i, j, 0], local[i, j, 1]
            pts[i * t + j, 0] = ox[b] + c * lx - s * ly
            pts[i * t + j, 1] = oy[b] + s * lx + c * ly
    seg_len = np.empty(ns)
    grads = np.zeros((ns, 3))
    phi = np.empty(ns)
    ratios = np.empty(ns)
    cable_len = np.zeros(m)
    cable_rate = np.zeros(m)
    cable_grad = np.zeros((m, 3))
    jac = np.zeros((3, m))
    ux = np.empty(t - 1)
    uy = np.empty(t - 1)
    rates = np.empty(t - 1)
    for i in range(m):
        for j in range(t - 1):
            a_idx, b_idx = i * t + j, i * t + j + 1
            dx = pts[b_idx, 0] - pts[a_idx, 0]
            dy = pts[b_idx, 1] - pts[a_idx, 1]
            ln = math.sqrt(dx * dx + dy * dy)
            ux[j], uy[j] = dx / ln, dy / ln
            s_idx = i * (t - 1) + j
            seg_len[s_idx] = ln
            rate = 0.0
            for k in range(3):
                g = 0.0
                if bodies[i, j + 1] >= k + 1:
                    g += (pts[b_idx, 0] - ox[k + 1]) * uy[j] - (pts[b_idx, 1] - oy[k + 1]) * ux[j]
                if bodies[i, j] >= k + 1:
                    g -= (pts[a_idx, 0] - ox[k + 1]) * uy[j] - (pts[a_idx, 1] - oy[k + 1]) * ux[j]
                grads[s_idx, k] = g
                cable_grad[i, k] += g
                rate += g * qd[k]
            rates[j] = rate
            cable_len[i] += ln
            cable_rate[i] += rate
        beyond = 0.0
        # sliding speed beyond each point: cumulative from the anchor backwards
        slide = np.empty(t - 1)
        for j in range(t - 2, -1, -1):
            beyond += rates[j]
            slide[j] = beyond
        exponent = 0.0
        for j in range(t - 1):
            in_x, in_y = (entry[i, 0], entry[i, 1]) if j == 0 else (ux[j - 1], uy[j - 1])
            cphi = min(max(in_x * ux[j] + in_y * uy[j], -1.0), 1.0)
            s_idx = i * (t - 1) + j
            phi[s_idx] = math.acos(cphi)
            direction = 1.0 if paid_out else math.tanh(slide[j] / v_sat)
            exponent += mu * phi[s_idx] * direction
            ratios[s_idx] = math.exp(exponent)
            for k in range(3):
                jac[k, i] -= grads[s_idx, k] * ratios[s_idx]
    return pts, seg_len, grads, phi, ratios, cable_len, cable_rate, cable_grad, jac
