"""The agent's configuration: one TOML file, validated at start with every error named.

Units: lengths in the calibration in mm and rad (as in the planner's machine configuration);
motion limits in m/s, m/s² and m (as the UR controller takes them).

Example (``agent.toml``)::

    [service]
    url = "http://127.0.0.1:8000"
    machine_id = "ur5-cell-1"
    pool = "cell-a"                  # optional
    key_file = "/etc/hollowprint/machine.key"   # or key = "hp_..."

    [robot]
    host = "192.168.1.10"
    driver = "ur_rtde"               # or "sim" (dry run)

    [calibration]                    # must match the calibration the plan was made for
    mount = "nozzle_on_robot"
    plate_pose = [0.0, -400.0, 0.0, 0.0, 0.0, 0.0]
    tool_offset = [0.0, 0.0, 120.0, 0.0, 0.0, 0.0]

    [motion]
    max_speed = 0.25                 # m/s, TCP
    acceleration = 0.5               # m/s²
    blend = 0.0002                   # m, between path points of one loop
    approach_speed = 0.05            # m/s, the retract along the nozzle that starts every run
    approach_lift = 0.02             # m, its length (0: none)

    [extruder]
    driver = "ur_analog"             # sim | ur_digital | ur_analog | serial
    analog_pin = 0
    digital_pin = 0
    max_rate = 12.0                  # mm/s of filament at full analog output

    [agent]
    journal = "/var/lib/hollowprint/journal.db"
"""
from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from planner.machine_config import Ur5Calibration


class ConfigError(Exception):
    """The agent's configuration is unusable; the message names every bad field."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class ServiceSection(_Strict):
    url: str = Field(pattern=r"^https?://[^\s/]+(/.*)?$", description="the planning service's base URL")
    machine_id: str = Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.\-]+$")
    pool: str | None = Field(None, min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.\-]+$")
    key: str | None = Field(None, description="the machine API key (prefer key_file)")
    key_file: Path | None = None
    timeout: float = Field(10.0, gt=0, le=120, description="s per request")

    @model_validator(mode="after")
    def _one_key(self) -> ServiceSection:
        if (self.key is None) == (self.key_file is None):
            raise ValueError("give exactly one of key or key_file")
        return self

    def api_key(self) -> str:
        if self.key is not None:
            return self.key
        try:
            return self.key_file.read_text().strip()
        except OSError as exc:
            raise ConfigError(f"service.key_file: cannot read {self.key_file}: {exc.strerror or exc}") from None


class RobotSection(_Strict):
    host: str = Field("127.0.0.1", min_length=1)
    driver: Literal["ur_rtde", "sim"] = "ur_rtde"
    connect_timeout: float = Field(10.0, gt=0, le=120, description="s")
    stall_timeout: float = Field(0.5, gt=0, le=10, description="s without fresh robot state before a move is "
                                                                 "given up (RTDE streams at 125-500 Hz)")
    command_timeout: float = Field(5.0, gt=0, le=300, description="s for a non-motion command")
    path_upload_timeout: float = Field(10.0, gt=0, le=600, description="s for a path to be taken by the "
                                                                        "controller (plus 2 ms per waypoint)")
    script_restart_timeout: float = Field(5.0, gt=0, le=120, description="s for the controller to run a "
                                                                         "re-uploaded control script")


class MotionSection(_Strict):
    max_speed: float = Field(0.25, gt=0, le=1.0, description="m/s, largest TCP speed the agent commands")
    acceleration: float = Field(0.5, gt=0, le=5.0, description="m/s²")
    blend: float = Field(0.0002, ge=0, le=0.01, description="m, blend radius inside a loop")
    approach_speed: float = Field(0.05, gt=0, le=0.5, description="m/s, the retract that starts every run")
    approach_lift: float = Field(0.02, ge=0, le=0.2, description="m, straight retract along the nozzle axis "
                                                                 "before the joint move to the first waypoint")
    joint_speed: float = Field(0.5, gt=0, le=3.0, description="rad/s for moveJ to the start")


class ExtruderSection(_Strict):
    driver: Literal["sim", "ur_digital", "ur_analog", "serial"] = "sim"
    digital_pin: int = Field(0, ge=0, le=7)
    analog_pin: int = Field(0, ge=0, le=1)
    max_rate: float = Field(12.0, gt=0, description="mm/s of filament at full analog output")
    serial_port: str | None = None
    baud: int = Field(115200, gt=0)

    @model_validator(mode="after")
    def _serial(self) -> ExtruderSection:
        if self.driver == "serial" and not self.serial_port:
            raise ValueError("extruder.serial_port is required for the serial driver")
        return self


class AgentSection(_Strict):
    journal: Path = Path("hollowprint-agent/journal.db")
    work_dir: Path = Path("hollowprint-agent/work")
    poll_seconds: float = Field(2.0, gt=0, le=60)
    renew_seconds: float = Field(5.0, gt=0, le=20, description="lease renewal period (the lease is 30 s)")


class AgentConfig(_Strict):
    service: ServiceSection
    robot: RobotSection = RobotSection()
    calibration: Ur5Calibration = Ur5Calibration()
    motion: MotionSection = MotionSection()
    extruder: ExtruderSection = ExtruderSection()
    agent: AgentSection = AgentSection()

    @classmethod
    def from_mapping(cls, doc: dict) -> AgentConfig:
        try:
            return cls.model_validate(doc)
        except ValidationError as exc:
            parts = [f"{'.'.join(str(p) for p in e['loc']) or '(config)'}: {e['msg']}" for e in exc.errors()]
            raise ConfigError("invalid agent configuration: " + "; ".join(parts)) from None

    @classmethod
    def from_file(cls, path: str | Path) -> AgentConfig:
        p = Path(path)
        try:
            doc = tomllib.loads(p.read_text())
        except OSError as exc:
            raise ConfigError(f"cannot read {p}: {exc.strerror or exc}") from None
        except tomllib.TOMLDecodeError as exc:
            raise ConfigError(f"{p} is not valid TOML: {exc}") from None
        return cls.from_mapping(doc)
