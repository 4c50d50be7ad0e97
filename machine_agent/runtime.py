"""Building the agent's parts from its configuration (driver, extruder, client, journal)."""
from __future__ import annotations

from .agent import Agent
from .config import AgentConfig


def build_driver(cfg: AgentConfig):
    if cfg.robot.driver == "sim":
        from .driver import SimDriver
        return SimDriver()
    from .ur_driver import UrRtdeDriver
    return UrRtdeDriver(cfg.robot.host, connect_timeout=cfg.robot.connect_timeout,
                        stall_timeout=cfg.robot.stall_timeout, command_timeout=cfg.robot.command_timeout,
                        path_upload_timeout=cfg.robot.path_upload_timeout,
                        script_restart_timeout=cfg.robot.script_restart_timeout)


def build_extruder(cfg: AgentConfig, driver):
    from . import extruder as ex
    e = cfg.extruder
    if e.driver == "sim":
        return ex.SimExtruder()
    if e.driver in ("ur_digital", "ur_analog"):
        return ex.UrIoExtruder(driver, e.digital_pin, e.analog_pin if e.driver == "ur_analog" else None, e.max_rate)
    return ex.SerialExtruder(e.serial_port, e.baud)


def build_agent(cfg: AgentConfig) -> Agent:
    """The agent with its parts; the robot is connected by the agent's loop (and reconnected
    after a lost link), so an agent started before its robot waits for it."""
    driver = build_driver(cfg)
    return Agent(cfg, driver, build_extruder(cfg, driver))
