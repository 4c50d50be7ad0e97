"""Both UR5 mounts: the robot carrying the nozzle past a fixed plate, or the part past a fixed nozzle."""
from __future__ import annotations

import math

import numpy as np

import tests.arm_oracle as arm_oracle
from planner import ur5
from planner.machine_config import Ur5Calibration
from planner.toolpath_model import Move, Toolpath
from planner.ur5_program import waypoint_poses


def _toolpath() -> Toolpath:
    rng = np.random.default_rng(3)
    m = 50
    pos = rng.uniform([-20, -20, 0], [20, 20, 40], size=(m, 3))
    tilt = np.radians(rng.uniform(0, 40, m))
    az = rng.uniform(0, 2 * math.pi, m)
    axis = np.column_stack([np.sin(tilt) * np.cos(az), np.sin(tilt) * np.sin(az), np.cos(tilt)])
    return Toolpath(pos=pos, axis=axis, layer=np.zeros(m), kind=np.full(m, int(Move.PRINT)),
                    thickness=np.full(m, 0.2), feed=np.full(m, 20.0), e=np.full(m, 0.01))


def _rodrigues(rv):
    return arm_oracle.rotvec(rv)


def test_nozzle_on_robot_puts_the_tcp_on_the_toolpath():
    tp = _toolpath()
    cal = Ur5Calibration(plate_pose=(10.0, -420.0, 5.0, 0.0, 0.0, 0.3))
    tcp, flange = waypoint_poses(tp, cal)
    R = _rodrigues(cal.plate_pose[3:])
    want = tp.pos @ R.T + np.asarray(cal.plate_pose[:3])
    assert np.abs(tcp[:, :3, 3] - want).max() < 1e-9
    # the TCP z axis points along the flow, −n, in the base frame
    assert np.abs(tcp[:, :3, 2] + tp.axis @ R.T).max() < 1e-12
    # flange · tool offset = TCP
    T_tool = ur5.pose_to_matrix(np.asarray(cal.tool_offset))
    assert np.abs(flange @ T_tool - tcp).max() < 1e-9


def test_part_on_robot_brings_each_point_to_the_fixed_nozzle():
    tp = _toolpath()
    cal = Ur5Calibration(mount="part_on_robot", nozzle_pose=(50.0, -380.0, 200.0, math.pi, 0.0, 0.0),
                         tool_offset=(0.0, 0.0, 60.0, 0.0, 0.0, 0.0))
    plate, flange = waypoint_poses(tp, cal)
    tip = np.asarray(cal.nozzle_pose[:3])
    z_nozzle = _rodrigues(cal.nozzle_pose[3:])[:, 2]
    # the waypoint's plate-frame point sits at the nozzle tip ...
    p_base = np.einsum("nij,nj->ni", plate[:, :3, :3], tp.pos) + plate[:, :3, 3]
    assert np.abs(p_base - tip).max() < 1e-9
    # ... with its build direction pointing up into the nozzle (against the flow)
    n_base = np.einsum("nij,nj->ni", plate[:, :3, :3], tp.axis)
    assert np.abs(n_base + z_nozzle).max() < 1e-12
    T_tool = ur5.pose_to_matrix(np.asarray(cal.tool_offset))
    assert np.abs(flange @ T_tool - plate).max() < 1e-9
