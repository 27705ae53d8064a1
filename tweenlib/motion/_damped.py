"""The exact flow of a damped oscillator over a time step (internal).

For ``y = x − g`` the spring ``m·x'' = −k·(x − g) − c·x'`` is ``y'' + 2α·y' + ω₀²·y = 0`` with
``α = c / 2m`` and ``ω₀² = k / m``. Its solution over a step ``t`` is linear in the state::

    y(t) = a11·y0 + a12·v0        a11 = E_C + α·E_S      a12 = E_S
    v(t) = a21·y0 + a22·v0        a21 = −ω₀²·E_S          a22 = E_C − α·E_S

with ``E_C = e^{−αt}·C(t)``, ``E_S = e^{−αt}·S(t)`` and, for ``β² = α² − ω₀²``,
``C = cosh βt, S = sinh(βt)/β`` (over-damped), ``C = cos ωd·t, S = sin(ωd·t)/ωd`` with
``ωd² = −β²`` (under-damped), ``C = 1, S = t`` (critical). Differentiating checks it:
``C' = β²·S`` and ``S' = C`` in every regime (any ODE text, e.g. Kreyszig, *Advanced
Engineering Mathematics*, §2.4).

Near ``ζ = 1`` the forms meet without cancellation: ``sin(ωd·t)/ωd → t`` and
``sinh(βt)/β → t`` are each computed to full relative precision. Over-damped terms are
built from the two decays ``λs = ω₀² / (α + β)`` (the slow one, written so it does not
cancel when ``α ≫ ω₀``) and ``λf = α + β``: ``E_C = (e^{−λs·t} + e^{−λf·t}) / 2``,
``E_S = e^{−λs·t}·(1 − e^{−2βt}) / 2β`` via ``expm1``, and ``a22 = e^{−λf·t} − λs·E_S`` (the
textbook ``E_C − α·E_S`` loses digits when heavily over-damped). Nothing overflows for
large ``t``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

Coefficients = tuple[float, float, float, float]


def flow(alpha: float, omega0_sq: float, beta_sq: float, t: float) -> Coefficients:
    """``(a11, a12, a21, a22)`` of the oscillator over time ``t`` (pure Python floats).

    >>> a11, a12, a21, a22 = flow(1.0, 1.0, 0.0, 0.0)  # zero time: the identity
    >>> (a11, a12, a21, a22)
    (1.0, 0.0, -0.0, 1.0)
    """
    if beta_sq < 0.0:  # under-damped
        wd = math.sqrt(-beta_sq)
        e = math.exp(-alpha * t)
        if wd * t == math.inf:  # no float phase: decayed to nothing, or refused
            if e == 0.0:
                return 0.0, 0.0, 0.0, 0.0
            raise ValueError(
                f"dt={t!r} is too long for a spring ringing at {wd!r} rad/s: its phase "
                "overflows the float range"
            )
        ec = e * math.cos(wd * t)
        es = e * math.sin(wd * t) / wd
        return ec + alpha * es, es, -omega0_sq * es, ec - alpha * es
    if beta_sq == 0.0:  # critical
        e = math.exp(-alpha * t)
        es = t * e
        return e + alpha * es, es, -omega0_sq * es, e - alpha * es
    beta = math.sqrt(beta_sq)
    fast = alpha + beta
    slow = omega0_sq / fast
    e_slow = math.exp(-slow * t)
    e_fast = math.exp(-fast * t)
    es = e_slow * -math.expm1(-2.0 * beta * t) / (2.0 * beta)
    ec = 0.5 * (e_slow + e_fast)
    return ec + alpha * es, es, -omega0_sq * es, e_fast - slow * es


def critical_flow(omega: float, t: float) -> Coefficients:
    """``flow`` for ``α = ω₀ = ω`` (SmoothDamp), with the common factor written once."""
    e = math.exp(-omega * t)
    es = t * e
    w_es = omega * es  # ωt·e^{−ωt} <= 1/e: ω²·es as ω·(ω·es) overflows only if it must
    return e + w_es, es, -omega * w_es, e - w_es


def critical_flow_array(omega: float, t: Any) -> tuple[Any, Any, Any, Any]:
    """``critical_flow`` for an array of step times (one per row)."""
    e = np.exp(-omega * t)
    es = t * e
    w_es = omega * es
    return e + w_es, es, -omega * w_es, e - w_es
