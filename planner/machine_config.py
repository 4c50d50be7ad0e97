"""Machine settings for the programs a plan produces: the A/C table-table machine for G-code
and the UR5 cell (calibration, nozzle collision model). One pydantic model, ``MachineConfig``,
read from JSON (``hollowprint plan --machine FILE``) or given by the service.

Units: millimetres; angles in degrees except UR rotation vectors and joint values, which
follow Universal Robots' convention (radians).
"""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from .errors import ParameterError
from .params import field_errors

Vec3 = tuple[float, float, float]
Pose6 = tuple[float, float, float, float, float, float]


class AcMachineConfig(BaseModel):
    """Table-table A/C machine (see :mod:`planner.machine_ac` for the kinematic model)."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    name: str = "ac-table-table"
    a_center: Vec3 = Field((0.0, 0.0, 0.0), description="a point on the A axis, machine frame, mm")
    c_center: Vec3 = Field((0.0, 0.0, 0.0), description="a point on the C axis at A = 0, machine frame, mm")
    plate_origin: Vec3 = Field((0.0, 0.0, 0.0), description="machine position of the plate origin at A = C = 0, mm")
    a_limits: tuple[float, float] = Field((-120.0, 120.0), description="degrees")
    c_limits: tuple[float, float] | None = Field(None, description="degrees; None: continuous")

    @model_validator(mode="after")
    def _valid_machine(self) -> AcMachineConfig:
        from .errors import PlanError
        try:
            self.build()
        except PlanError as exc:
            raise ValueError(exc.message) from None
        return self

    def build(self):
        from .machine_ac import AcMachine
        return AcMachine(name=self.name, a_center=self.a_center, c_center=self.c_center,
                         plate_origin=self.plate_origin, a_limits=self.a_limits, c_limits=self.c_limits)


class NozzleModel(BaseModel):
    """Collision model of the print head: a cone from the tip along the nozzle axis, then a
    cylinder (heater block, hot end, carriage) above it."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    cone_half_angle: float = Field(30.0, gt=0, lt=89, description="degrees")
    cone_height: float = Field(6.0, gt=0, description="mm")
    cylinder_radius: float = Field(12.0, gt=0, description="mm")
    cylinder_height: float = Field(50.0, gt=0, description="mm")

    @model_validator(mode="after")
    def _cone_fits(self) -> NozzleModel:
        if self.cone_height * math.tan(math.radians(self.cone_half_angle)) > self.cylinder_radius + 1e-9:
            raise ValueError("the nozzle cone is wider than the cylinder above it")
        return self


class BoxObstacle(BaseModel):
    """A fixed obstacle in the cell: a box in the robot's base frame (enclose a mesh, a fixture or
    a wall in one or more boxes)."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    name: str = Field(..., min_length=1, max_length=60, description="named in refusals and the report")
    center: Vec3 = Field(..., description="box centre in the base frame, mm")
    size: Vec3 = Field(..., description="edge lengths along the box's own axes, mm")
    rotation: Vec3 = Field((0.0, 0.0, 0.0), description="rotation vector of the box's axes in the base frame, rad")

    @model_validator(mode="after")
    def _positive(self) -> BoxObstacle:
        if min(self.size) <= 0:
            raise ValueError("box sizes must be positive")
        return self


class HullObstacle(BaseModel):
    """A fixed obstacle given by points (e.g. a fixture mesh's vertices, base frame, mm): the
    arm keeps clear of their convex hull."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    name: str = Field(..., min_length=1, max_length=60, description="named in refusals and the report")
    vertices: list[Vec3] = Field(..., min_length=4, max_length=20_000, description="points in the base frame, mm")

    @model_validator(mode="after")
    def _solid(self) -> HullObstacle:
        import numpy as np
        v = np.asarray(self.vertices, float)
        if not np.all(np.isfinite(v)):
            raise ValueError("hull vertices must be finite")
        c = v - v.mean(axis=0)
        if np.linalg.matrix_rank(c, tol=1e-6 * max(float(np.abs(c).max()), 1e-9)) < 3:
            raise ValueError("hull vertices must span a solid (not all on one plane)")
        return self


class ToolCapsule(BaseModel):
    """Part of the tool (nozzle holder, extruder) as a capsule: a segment and a radius in the
    flange frame (DH frame 6: z out of the flange), mm."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    a: Vec3
    b: Vec3
    radius: float = Field(..., gt=0, le=300)


class Ur5Cell(BaseModel):
    """What surrounds the arm (see :mod:`planner.arm`): the plate as a box, the pedestal, fixed
    obstacles, the tool's capsules and the links' radii. The table is ``table_z``; every link
    keeps ``link_clearance`` from all of them and from the part printed so far."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    plate_size: tuple[float, float] = Field((300.0, 300.0), description="plate extent along its x and y, centred "
                                                                          "on the plate origin, mm")
    plate_thickness: float = Field(10.0, ge=0, description="the plate box reaches this far below its surface, mm")
    pedestal_radius: float = Field(100.0, ge=0, description="radius of the column the base stands on when "
                                                            "table_z is below the base plane, mm (0: none)")
    obstacles: list[BoxObstacle | HullObstacle] = Field(default_factory=list, max_length=64,
                                                        description="boxes, or point sets the arm avoids the convex "
                                                                    "hull of")
    tool: list[ToolCapsule] | None = Field(None, max_length=8, description="the tool's capsules; default one of "
                                           "tool_radius from the flange to where the nozzle model begins")
    tool_radius: float = Field(30.0, gt=0, le=300, description="radius of the default tool capsule, mm")
    nozzle_length: float = Field(56.0, ge=0, le=500, description="the default tool capsule ends this far above the "
                                 "nozzle tip, mm (the nozzle model's cone and cylinder, 6 + 50 mm, take the rest)")
    self_clearance: float = Field(5.0, ge=0, le=200, description="mm between non-adjacent links' capsules")
    link_radii: dict[Literal["base", "shoulder", "upper arm", "elbow", "forearm", "wrist 1", "wrist 2", "wrist 3"],
                     float] | None = Field(None, description="capsule radius per link, mm (default planner.arm.LINK_RADII)")


#: the default start pose: elbow up, the arm over the plate side (q1 ≈ −74°), nozzle pointing down
#: 250 mm above the default plate origin (0, −400, 0) mm — the IK branch every link of which stays
#: above the table for table work (issue 19). The pose the operator puts the robot in before a job.
Q_START_ELBOW_UP = (-1.2944, -1.7858, -1.4889, 1.7039, -1.5708, 0.2764)


class Ur5Calibration(BaseModel):
    """Where the plate and the nozzle are in the UR5's base frame.

    Poses are [x, y, z, rx, ry, rz]: position in mm, rotation vector in radians (UR's
    axis-angle convention). ``mount``:
    - ``nozzle_on_robot`` the robot carries the nozzle (tool offset = nozzle tip in the flange
      frame, TCP z axis along the flow, i.e. −n); the plate is fixed at ``plate_pose``;
    - ``part_on_robot`` the robot carries the plate (tool offset = plate frame in the flange
      frame) past a fixed nozzle at ``nozzle_pose`` (its z axis along the flow).
    """

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    mount: Literal["nozzle_on_robot", "part_on_robot"] = "nozzle_on_robot"
    plate_pose: Pose6 = Field((0.0, -400.0, 0.0, 0.0, 0.0, 0.0), description="plate frame in the base frame")
    tool_offset: Pose6 = Field((0.0, 0.0, 120.0, 0.0, 0.0, 0.0), description="TCP (nozzle tip or plate) in the flange frame")
    nozzle_pose: Pose6 = Field((0.0, -400.0, 150.0, math.pi, 0.0, 0.0),
                               description="fixed nozzle tip in the base frame (part_on_robot only)")
    q_start: tuple[float, float, float, float, float, float] = Field(
        Q_START_ELBOW_UP,
        description="joint values the program starts from, rad: the IK chain keeps this configuration's branch "
                    "(default: elbow up, nozzle pointing down 250 mm above the default plate origin)")
    joint_limits: list[tuple[float, float]] | None = Field(None, description="per joint [lo, hi] rad; default ±2π")
    table_z: float | None = Field(
        None, description="height of the table in the base frame, mm (default: the robot's own mounting plane "
                          "z = 0, or the plate's plane if that is lower, for nozzle_on_robot)")
    link_clearance: float = Field(10.0, ge=0, le=500, description="mm every link's capsule (upper arm, forearm, "
                                  "wrists, tool...) keeps from the table, the plate, the obstacles and the part printed")
    cell: Ur5Cell = Ur5Cell()
    min_wrist: float = Field(0.05, ge=0, lt=1, description="smallest |sin q5| allowed")
    min_elbow: float = Field(0.05, ge=0, lt=1, description="smallest |sin q3| allowed")
    min_shoulder_mm: float = Field(20.0, ge=0, description="smallest distance of the wrist from the base axis, mm")
    max_joint_step: float = Field(0.5, gt=0, description="largest joint change between waypoints, rad")
    max_tcp_speed: float = Field(250.0, gt=0, le=1000.0,
                                 description="mm/s; faster moves fail the preflight (the UR5 tops out at 1 m/s)")


    @property
    def table(self) -> float:
        """The table's height in the base frame (mm), with its default."""
        if self.table_z is not None:
            return float(self.table_z)
        return min(0.0, float(self.plate_pose[2])) if self.mount == "nozzle_on_robot" else 0.0


class MachineConfig(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    ac: AcMachineConfig = AcMachineConfig()
    ur5: Ur5Calibration = Ur5Calibration()
    nozzle: NozzleModel = NozzleModel()
    programs: tuple[Literal["gcode", "ur5"], ...] = Field(("gcode", "ur5"), description="programs to write")

    @classmethod
    def from_mapping(cls, values: dict[str, Any]) -> MachineConfig:
        try:
            return cls.model_validate(values)
        except ValidationError as exc:
            raise ParameterError("invalid machine configuration: " + "; ".join(
                f"{e['field']}: {e['message']}" for e in field_errors(exc)), errors=field_errors(exc)) from None

    @classmethod
    def from_file(cls, path: str | Path | None) -> MachineConfig:
        if path is None:
            return cls()
        try:
            data = json.loads(Path(path).read_text())
        except (OSError, ValueError) as exc:
            raise ParameterError(f"cannot read machine configuration {path}: {exc}") from None
        if not isinstance(data, dict):
            raise ParameterError("the machine configuration must be a JSON object")
        return cls.from_mapping(data)
