"""Reference values Pinocchio is checked against, independent of Pinocchio and of symdyn.

- The Robotics Toolbox fixtures `tests/fixtures/<robot>.json` (see the
  "conventions" text in each file): 1e-9.
- For the study's arm, the ERRATA reference values (an independent symbolic
  Lagrange derivation), printed to six or seven significant digits: 5e-6.

Pinocchio's rnea has no joint friction (model.damping/friction are not used by
it), so where a spec has viscous or Coulomb friction the toolbox's friction
torque, rebuilt from the spec's joint-side drive parameters exactly as the
fixture's conventions define it, is subtracted from the reference rne. The
armature is in Pinocchio's model (model.armature enters rnea and crba).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from spec_to_model import PinModel

FIXTURE_TOLERANCE = 1e-9
ERRATA_TOLERANCE = 5e-6  # half a unit in the last printed digit, with margin


@dataclass
class Case:
    """One state and the reference values at it (matrices as nested lists or arrays)."""

    source: str
    tolerance: float
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    expected: dict[str, np.ndarray] = field(default_factory=dict)


def friction(model: PinModel, qd: np.ndarray) -> np.ndarray:
    """viscous qd + (coulomb+ if qd > 0, coulomb- if qd < 0, 0 at rest), per joint."""
    out = np.zeros(model.dof)
    for i, (joint, v) in enumerate(zip(model.joints, qd)):
        coulomb = joint.coulomb[0] if v > 0 else joint.coulomb[1] if v < 0 else 0.0
        out[i] = joint.viscous * v + coulomb
    return out


def fixture_cases(path: Path, model: PinModel) -> list[Case]:
    """Every state of a toolbox fixture, in the quantities the C++ bench compares."""
    data = json.loads(path.read_text())
    if not np.allclose(data["gravity"], model.gravity, rtol=0, atol=0):
        raise ValueError(f"{path}: gravity {data['gravity']} differs from the spec's {model.gravity.tolist()}")
    if not data["states"]:
        raise ValueError(f"{path}: no states: nothing to check Pinocchio against")
    cases = []
    for k, state in enumerate(data["states"]):
        q, qd, qdd = (np.array(state[key], dtype=float) for key in ("q", "qd", "qdd"))
        if not q.shape == qd.shape == qdd.shape == (model.dof,):
            raise ValueError(f"{path}: state {k} has {q.size} joints, the spec {model.dof}")
        coriolis = np.array(state["coriolis"])
        gravload = np.array(state["gravload"])
        cases.append(
            Case(
                source=path.name,
                tolerance=FIXTURE_TOLERANCE,
                q=q,
                qd=qd,
                qdd=qdd,
                expected={
                    "tau": np.array(state["rne"]) - friction(model, qd),
                    "M": np.array(state["inertia"]),
                    "g": gravload,
                    "C": coriolis,
                    "Cqd": coriolis @ qd,
                    "nle": coriolis @ qd + gravload,
                    "fkine": np.array(state["fkine"]),
                    "jacob0": np.array(state["jacob0"]),
                },
            )
        )
    return cases


def errata_case() -> Case:
    """ERRATA.md, "Reference values for this robot", at its state."""
    b = np.array([[1.156187, 0, 0], [0, 4.57, 0.250455], [0, 0.250455, 0.046774]])
    c_qd = np.array([9.785028, -7.085400, 6.290375])
    g = np.array([0, 44.8317, 2.456959])
    return Case(
        source="ERRATA.md",
        tolerance=ERRATA_TOLERANCE,
        q=np.array([math.pi / 6, -0.15, -math.pi / 3]),
        qd=np.array([9.0, 14.0, -7.0]),
        qdd=np.array([-4.0, 2.5, 5.0]),
        expected={
            "M": b,
            "Cqd": c_qd,
            "g": g,
            "nle": c_qd + g,
            "tau": np.array([5.160281, 50.423573, 9.607341]),
        },
    )
