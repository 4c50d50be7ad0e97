"""The one parameter model shared by the CLI, the API and the web form (spec §3a).

Lengths in millimetres, angles in degrees. Fields left as ``None`` take their default from
the nozzle diameter (k_min = 0.1·R0, k_max = 0.9·R0, min_wall = R0, geodesic_threshold =
k_max); :meth:`PlanParams.resolved` returns a copy with every value filled in.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from .errors import ParameterError

Units = Literal["mm", "cm", "m", "inch"]
UNIT_SCALE = {"mm": 1.0, "cm": 10.0, "m": 1000.0, "inch": 25.4}


class PlanParams(BaseModel):
    # allow_inf_nan=False: numbers are finite (the API stores them as JSON, where NaN/inf become null)
    model_config = ConfigDict(extra="forbid", validate_assignment=True, allow_inf_nan=False)

    # --- process (spec §3a) ---
    nozzle_diameter: float = Field(0.4, gt=0, le=5, description="R0, mm; bead width w1 = R0")
    filament_diameter: float = Field(1.75, gt=0, le=5, description="mm; r_m is half of it")
    layer_thickness_min: float | None = Field(None, gt=0, description="k_min, mm (default 0.1·R0)")
    layer_thickness_max: float | None = Field(None, gt=0, description="k_max, mm (default 0.9·R0)")
    overhang_angle: float = Field(45.0, gt=0, lt=90, description="alpha, degrees")
    overhang_margin: float = Field(0.0, ge=0, lt=45, description="degrees kept clear of alpha")
    min_wall: float | None = Field(None, gt=0, description="l_L, mm (default R0)")
    shell_thickness: float = Field(0.8, gt=0, description="solid roof and floor, mm")
    hollow_mode: Literal["paper", "maximal", "solid"] = "paper"
    geodesic_threshold: float | None = Field(None, gt=0, description="radius of N(S0), mm (default k_max)")
    max_tilt: float = Field(90.0, gt=0, le=90, description="largest angle of a build direction from +Z, degrees")
    clearance: float = Field(5.0, gt=0, description="retract distance along n before a rotation, mm")
    print_speed: float = Field(20.0, gt=0, le=500.0, description="mm/s")
    travel_speed: float = Field(60.0, gt=0, le=1000.0, description="mm/s")
    plate_contact: float = Field(0.1, ge=0, le=2, description="mm: facets whose corners all lie within this height "
                                                             "of the plate rest on it (spec §2 tolerances)")
    overhang_feature: float | None = Field(
        None, ge=0, le=10, description="mm: overhang patches too narrow to hold a disc of this diameter are "
                                       "tessellation noise, not overhangs (default R0/4)")
    support: Literal["minimal", "none"] = Field(
        "minimal", description="minimal: print support only under the overhang patches no orientation or direction "
                               "prints support-free (spec §2c); none: refuse such a part, naming the patch")
    support_density: float = Field(0.2, gt=0.05, le=1.0, description="share of the support's area its sparse lines "
                                                                      "fill (the interface under the part is dense)")

    # --- intake ---
    units: Units = Field("mm", description="unit of the file's coordinates")
    rotation: list[float] | None = Field(
        None, description="explicit orientation: [rx, ry, rz] degrees (XYZ Euler) or a 3x3 row-major matrix (9 numbers)")
    orientation: Literal["auto", "flat"] = Field(
        "auto", description="auto: try the candidate resting faces and keep the first that plans, least tilt "
                            "first; flat: the largest flat face down only; an explicit rotation overrides both")
    build_volume: tuple[float, float, float] = Field((500.0, 500.0, 500.0), description="x, y, z extent, mm")
    max_faces: int = Field(2_000_000, gt=0, description="larger meshes are rejected")
    repair: bool = Field(True, description="repair what can be repaired safely (reported)")

    # --- skeleton (§4.1) ---
    skeleton_samples: int = Field(2000, ge=200, le=20000, description="surface samples for the contraction")
    seed: int = Field(0, ge=0, description="random seed (sampling); the plan is deterministic for a seed")

    # --- sequence optimiser (§4.2) ---
    max_step_tilt: float = Field(3.0, gt=0, le=15, description="trust region: largest change of direction per layer, degrees")
    search_tolerance: float = Field(1e-4, gt=0, le=0.01, description="mm: resolution of the exact correction of each layer")
    max_layers: int = Field(20000, gt=0)

    @field_validator("rotation")
    @classmethod
    def _rotation_shape(cls, v: list[float] | None) -> list[float] | None:
        if v is not None and len(v) not in (3, 9):
            raise ValueError("rotation takes 3 Euler angles (degrees) or 9 matrix entries")
        return v

    @field_validator("build_volume")
    @classmethod
    def _positive_volume(cls, v: tuple[float, float, float]) -> tuple[float, float, float]:
        if any(x <= 0 for x in v):
            raise ValueError("build_volume entries must be positive")
        return v

    @model_validator(mode="after")
    def _consistent(self) -> PlanParams:
        r0 = self.nozzle_diameter
        kmin = self.layer_thickness_min if self.layer_thickness_min is not None else 0.1 * r0
        kmax = self.layer_thickness_max if self.layer_thickness_max is not None else 0.9 * r0
        if kmin >= kmax:
            raise ValueError(f"layer_thickness_min ({kmin:g}) must be below layer_thickness_max ({kmax:g})")
        if kmax >= r0:
            raise ValueError(f"layer_thickness_max ({kmax:g}) must be below nozzle_diameter ({r0:g})")
        if self.overhang_margin >= self.overhang_angle:
            raise ValueError("overhang_margin must be smaller than overhang_angle")
        return self

    # derived values -------------------------------------------------------------
    @property
    def k_min(self) -> float:
        return self.layer_thickness_min if self.layer_thickness_min is not None else 0.1 * self.nozzle_diameter

    @property
    def k_max(self) -> float:
        return self.layer_thickness_max if self.layer_thickness_max is not None else 0.9 * self.nozzle_diameter

    @property
    def l_low(self) -> float:
        return self.min_wall if self.min_wall is not None else self.nozzle_diameter

    @property
    def geodesic_radius(self) -> float:
        return self.geodesic_threshold if self.geodesic_threshold is not None else self.k_max

    @property
    def feature_size(self) -> float:
        """overhang_feature, defaulted to R0/4."""
        return self.overhang_feature if self.overhang_feature is not None else 0.25 * self.nozzle_diameter

    @property
    def unit_scale(self) -> float:
        return UNIT_SCALE[self.units]

    def resolved(self) -> PlanParams:
        """A copy with every defaulted field written out (what artefacts record)."""
        return self.model_copy(update=dict(
            layer_thickness_min=self.k_min, layer_thickness_max=self.k_max,
            min_wall=self.l_low, geodesic_threshold=self.geodesic_radius, overhang_feature=self.feature_size))

    # construction helpers ---------------------------------------------------------
    @classmethod
    def from_mapping(cls, values: dict[str, Any]) -> PlanParams:
        """Validate, turning pydantic's errors into one :class:`ParameterError` naming the fields."""
        try:
            return cls.model_validate(values)
        except ValidationError as exc:
            raise ParameterError(_describe(exc), errors=field_errors(exc)) from None

    @classmethod
    def from_cli(cls, pairs: list[str], params_file: str | None = None) -> PlanParams:
        """Build from ``--params FILE`` (JSON) and ``--param k=v`` pairs (later wins).

        Values are parsed as JSON where possible (``0.3``, ``true``, ``[0,0,90]``), else
        taken as strings.
        """
        values: dict[str, Any] = {}
        if params_file:
            try:
                loaded = json.loads(Path(params_file).read_text())
            except (OSError, ValueError) as exc:
                raise ParameterError(f"cannot read parameter file {params_file}: {exc}") from None
            if not isinstance(loaded, dict):
                raise ParameterError("the parameter file must hold a JSON object")
            values.update(loaded)
        for pair in pairs:
            if "=" not in pair:
                raise ParameterError(f"--param expects name=value, got {pair!r}")
            key, raw = pair.split("=", 1)
            try:
                values[key.strip()] = json.loads(raw)
            except ValueError:
                values[key.strip()] = raw
        return cls.from_mapping(values)


def field_errors(exc: ValidationError) -> list[dict[str, Any]]:
    return [{"field": ".".join(str(p) for p in e["loc"]) or "(model)", "message": e["msg"]} for e in exc.errors()]


def _describe(exc: ValidationError) -> str:
    parts = [f"{e['field']}: {e['message']}" for e in field_errors(exc)]
    return "invalid parameters: " + "; ".join(parts)
