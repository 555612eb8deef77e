"""Robot spec (TOML, schema of issue 3) -> the Pinocchio model the C++ bench builds.

Pinocchio has no DH tables: a model is a tree of joints, each with a fixed
placement in its parent joint's frame and a motion about / along its own z
axis, plus bodies (inertias) rigidly attached to joints at a placement.

Standard DH, T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha), with the joint variable
in theta (revolute) or d (prismatic), both acting along z_{i-1}:

    joint i frame  J_i = F_{i-1} Rz(theta_c) Tz(d_c)  (then moved by q_i about/along z)
    link frame     F_i = J_i Tx(a_i) Rx(alpha_i)

so joint i sits at  [base if i = 1 else Tx(a_{i-1}) Rx(alpha_{i-1})] Rz(theta_c) Tz(d_c)
in joint i-1's frame, link i's inertia (given in F_i) is attached at
Tx(a_i) Rx(alpha_i), and the end effector is Tx(a_n) Rx(alpha_n) tool on joint n.

Modified (Craig) DH, T_i = Rx(alpha) Tx(a) Rz(theta) Tz(d): F_i = J_i, joint i
sits at [base if i = 1 else I] Rx(alpha_i) Tx(a_i) Rz(theta_c) Tz(d_c), bodies at
the identity, the end effector at `tool`.
"""

from __future__ import annotations

import ast
import math
import operator
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


class SpecError(ValueError):
    """A spec file this converter cannot turn into a model; the message says where."""


@dataclass
class PinJoint:
    """One Pinocchio joint (RZ or PZ) with its body and drive parameters."""

    name: str
    kind: str  # "revolute" or "prismatic"
    placement: np.ndarray  # 4x4, in the parent joint's frame
    mass: float
    com: np.ndarray  # in the body frame
    inertia: np.ndarray  # 3x3 about the centre of mass, body-frame axes
    body_placement: np.ndarray  # 4x4, body frame in this joint's frame
    armature: float = 0.0
    viscous: float = 0.0
    coulomb: tuple[float, float] = (0.0, 0.0)


@dataclass
class PinModel:
    """A serial chain as Pinocchio sees it."""

    name: str
    gravity: np.ndarray
    joints: list[PinJoint] = field(default_factory=list)
    ee_placement: np.ndarray = field(default_factory=lambda: np.eye(4))

    @property
    def dof(self) -> int:
        return len(self.joints)


_BINARY = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv}


def _number(value, where: str) -> float:
    """A TOML number, or a string such as "pi/2" or "-3*pi/4" (only pi, numbers, + - * /)."""

    def evaluate(node):
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            return float(node.value)
        if isinstance(node, ast.Name) and node.id == "pi":
            return math.pi
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            inner = evaluate(node.operand)
            return -inner if isinstance(node.op, ast.USub) else inner
        if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
            return _BINARY[type(node.op)](evaluate(node.left), evaluate(node.right))
        raise SpecError(f"{where}: cannot read {value!r} as a number (only numbers, pi, + - * /)")

    if isinstance(value, bool):
        raise SpecError(f"{where}: expected a number, found a boolean")
    if isinstance(value, (int, float)):
        result = float(value)
    elif isinstance(value, str):
        try:
            tree = ast.parse(value, mode="eval")
        except SyntaxError as e:
            raise SpecError(f"{where}: cannot read {value!r} as a number ({e.msg})") from None
        result = evaluate(tree.body)
    else:
        raise SpecError(f"{where}: expected a number, found {type(value).__name__}")
    if not math.isfinite(result):
        raise SpecError(f"{where}: {value!r} is not finite")
    return result


def _vector(value, n: int, where: str) -> np.ndarray:
    if not isinstance(value, list) or len(value) != n:
        raise SpecError(f"{where}: expected a list of {n} numbers, found {value!r}")
    return np.array([_number(v, f"{where}[{k}]") for k, v in enumerate(value)])


def rot_x(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def rot_z(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def trans(x: float, y: float, z: float) -> np.ndarray:
    t = np.eye(4)
    t[:3, 3] = (x, y, z)
    return t


def rpy_rotation(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """URDF convention R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def _transform(table, where: str) -> np.ndarray:
    """[base] / [tool]: `rotation` (3x3 row-major, nested or flat) or `rpy`, and `translation`."""
    t = np.eye(4)
    if table is None:
        return t
    if not isinstance(table, dict):
        raise SpecError(f"{where}: expected a table")
    unknown = set(table) - {"rotation", "rpy", "translation"}
    if unknown:
        raise SpecError(f"{where}: unknown field(s) {sorted(unknown)}")
    if "rotation" in table and "rpy" in table:
        raise SpecError(f"{where}: give either rotation or rpy, not both")
    if "rotation" in table:
        rows = table["rotation"]
        flat = [x for row in rows for x in row] if rows and isinstance(rows[0], list) else rows
        t[:3, :3] = _vector(flat, 9, f"{where}.rotation").reshape(3, 3)
    elif "rpy" in table:
        t[:3, :3] = rpy_rotation(*_vector(table["rpy"], 3, f"{where}.rpy"))
    if "translation" in table:
        t[:3, 3] = _vector(table["translation"], 3, f"{where}.translation")
    return t


def _inertia(joint: dict, mass: float, where: str) -> np.ndarray:
    """`inertia = [ixx, iyy, izz, ixy, ixz, iyz]` about the CoM, or `box = [x, y, z]` (solid box)."""
    if ("inertia" in joint) == ("box" in joint):
        raise SpecError(f"{where}: give exactly one of inertia or box")
    if "box" in joint:
        x, y, z = _vector(joint["box"], 3, f"{where}.box") ** 2
        return np.diag([mass * (y + z) / 12, mass * (x + z) / 12, mass * (x + y) / 12])
    xx, yy, zz, xy, xz, yz = _vector(joint["inertia"], 6, f"{where}.inertia")
    return np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])


_JOINT_FIELDS = {"name", "type", "theta", "d", "a", "alpha", "mass", "com", "inertia", "box", "limits", "drive"}


def load_spec(path: Path) -> PinModel:
    """Read a spec file into a Pinocchio chain description."""
    with open(path, "rb") as f:
        try:
            spec = tomllib.load(f)
        except tomllib.TOMLDecodeError as e:
            raise SpecError(f"{path}: {e}") from None
    unknown = set(spec) - {"name", "convention", "gravity", "base", "tool", "joint", "allow_nonphysical"}
    if unknown:
        raise SpecError(f"{path}: unknown top-level field(s) {sorted(unknown)}")
    convention = spec.get("convention", "standard")
    if convention not in ("standard", "modified"):
        raise SpecError(f"{path}: convention must be standard or modified, found {convention!r}")
    gravity = _vector(spec.get("gravity", [0.0, 0.0, -9.81]), 3, f"{path}: gravity")
    base = _transform(spec.get("base"), f"{path}: [base]")
    tool = _transform(spec.get("tool"), f"{path}: [tool]")
    rows = spec.get("joint", [])
    if not 1 <= len(rows) <= 12:
        raise SpecError(f"{path}: expected 1 to 12 [[joint]] tables, found {len(rows)}")

    model = PinModel(spec.get("name", path.stem), gravity)
    previous_link = base  # F_{i-1} relative to J_{i-1} (the world for i = 1)
    for i, row in enumerate(rows):
        where = f"{path}: joint {i + 1}"
        unknown = set(row) - _JOINT_FIELDS
        if unknown:
            raise SpecError(f"{where}: unknown field(s) {sorted(unknown)}")
        kind = row.get("type")
        if kind not in ("revolute", "prismatic"):
            raise SpecError(f"{where}: type must be revolute or prismatic, found {kind!r}")
        theta, d, a, alpha = (_number(row.get(k, 0.0), f"{where}.{k}") for k in ("theta", "d", "a", "alpha"))
        if "mass" not in row:
            raise SpecError(f"{where}: mass is missing")
        mass = _number(row["mass"], f"{where}.mass")
        com = _vector(row.get("com", [0.0, 0.0, 0.0]), 3, f"{where}.com")
        inertia = _inertia(row, mass, where)
        drive = row.get("drive", {})
        if not isinstance(drive, dict) or set(drive) - {"armature", "viscous", "coulomb"}:
            raise SpecError(f"{where}.drive: expected a table of armature, viscous, coulomb")
        coulomb = tuple(_vector(drive.get("coulomb", [0.0, 0.0]), 2, f"{where}.drive.coulomb"))

        if convention == "standard":
            placement = previous_link @ rot_z(theta) @ trans(0, 0, d)
            body = trans(a, 0, 0) @ rot_x(alpha)
            previous_link = body
        else:
            placement = previous_link @ rot_x(alpha) @ trans(a, 0, 0) @ rot_z(theta) @ trans(0, 0, d)
            body = np.eye(4)
            previous_link = np.eye(4)
        model.joints.append(
            PinJoint(
                name=row.get("name", f"q{i + 1}"),
                kind=kind,
                placement=placement,
                mass=mass,
                com=com,
                inertia=inertia,
                body_placement=body,
                armature=_number(drive.get("armature", 0.0), f"{where}.drive.armature"),
                viscous=_number(drive.get("viscous", 0.0), f"{where}.drive.viscous"),
                coulomb=coulomb,
            )
        )
    model.ee_placement = previous_link @ tool
    return model
