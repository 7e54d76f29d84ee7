"""The model's rest point and its linearisation (26)-(28): the equilibrium,
the Jacobian and its poles, theta_0 of (15) and the open loop's rate."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np
from scipy.optimize import fsolve

if TYPE_CHECKING:
    pass

from .model import Law, Plant, _rhs


def equilibrium(plant: Plant, law: Law, t: float = 1e9) -> np.ndarray:
    """The rest point of the closed loop at time t (constant plate and force):
    (25) for (17); theta_0 of (15) with the PD law alone."""
    f = _rhs(_frozen(plant, t), law)
    th_f = plant.theta_f(t)
    if law.kf == 0:

        def pd_only(x: np.ndarray) -> list[float]:
            return [f(0.0, [float(x[0]), 0.0, 0.0])[1]]

        x = fsolve(pd_only, [th_f], xtol=1e-13)
        return np.array([x[0], 0.0, 0.0])
    guess = [th_f, 0.0, law.kp / law.kf * (th_f - law.theta_d)]

    def pdf(x: np.ndarray) -> list[float]:
        r = f(0.0, [float(x[0]), 0.0, float(x[1])])
        return [r[1], r[2]]

    x = fsolve(pdf, [guess[0], guess[2]], xtol=1e-13)
    return np.array([x[0], 0.0, x[1]])


def _frozen(plant: Plant, t: float) -> Plant:
    fx, fy = plant.force(t)
    return replace(plant, fx=fx, fy=fy, ramp_s=0.0, pushes=(), plate=((0.0, plant.phi(t)[0]),), plate_blend_s=0.0)


def jacobian(plant: Plant, law: Law, t: float = 1e9, h: float = 1e-7) -> np.ndarray:
    """The closed loop's Jacobian at its rest point, by central differences of
    the model above (for K_f = 0 the integrator state is dropped)."""
    P = _frozen(plant, t)
    f = _rhs(P, law)
    x0 = equilibrium(plant, law, t)
    n = 2 if law.kf == 0 else 3
    J = np.zeros((n, n))
    for j in range(n):
        dx = np.zeros(3)
        dx[j] = h
        J[:, j] = (np.array(f(0.0, x0 + dx)) - np.array(f(0.0, x0 - dx)))[:n] / (2 * h)
    return J


def poles(plant: Plant, law: Law, t: float = 1e9) -> np.ndarray:
    """Eigenvalues of the linearised closed loop, slowest (largest real part) first."""
    ev = np.linalg.eigvals(jacobian(plant, law, t))
    return ev[np.argsort(-ev.real)]


def poles_eq26(plant: Plant, law: Law, t: float = 1e9) -> np.ndarray:
    """The same from the matrix (26) as the paper writes it (symmetric foot,
    level ground in the foot frame): a cross-check of the numerical Jacobian."""
    k = plant.mlg_env(t)
    ell = plant.span / 2
    A = np.array(
        [
            [0.0, 1.0, 0.0],
            [(k - law.kp) / plant.I, -law.kd / plant.I, law.kf / plant.I],
            [-law.kp / ell, -law.kd / ell, law.kf / ell],
        ]
    )
    if law.kf == 0:
        A = A[:2, :2]
    ev = np.linalg.eigvals(A)
    return ev[np.argsort(-ev.real)]


def theta0_pd(plant: Plant, law: Law, t: float = 1e9) -> float:
    """(15): where the PD law alone holds the body (linearised about theta_f)."""
    k = plant.mlg_env(t)
    th_f = plant.theta_f(t)
    return (law.kp * law.theta_d - k * th_f) / (law.kp - k)


def open_loop_rate(plant: Plant, t: float = 1e9) -> float:
    """sqrt(M L g sqrt(alpha^2 + beta^2) / I): how fast an uncontrolled body falls."""
    return math.sqrt(plant.mlg_env(t) / plant.I)
