# Type stubs of the extension wpg._wpg (python/src/module.cpp); the package wpg wraps it.
from typing import Any, Dict, List, Tuple

import numpy as np

class InputError(ValueError): ...
class IoError(OSError): ...
class SimulationError(RuntimeError): ...

mujoco_version: int
source_dir: str

class Scenario:
    name: str
    description: str
    steps: int
    source: str
    expect: Dict[str, Dict[str, float]]  # per mode: {"quintic": {...}, "cubic": {...}}
    replans: bool

def parse_scenario(text: str, source: str, robot: str) -> Scenario: ...

class Plan:
    end_time: float
    start_time: float
    stage_times: Dict[str, float]
    diagnostics: Dict[str, float]
    violations: List[Dict[str, Any]]  # time [s], step (-1: the final double support), what
    def sample(self, t: float) -> Dict[str, Any]: ...
    def arrays(self, dt: float) -> Dict[str, np.ndarray]: ...

def plan(scenario: Scenario, collocation: str, zmp_ends: str, vertical: str, horizon: int) -> Plan: ...

class LoopSetup:
    def __init__(self, model: str, controller_model: str, controller: str, sensors: str, model_error: str,
                 replan: bool, until: float, seed: int) -> None: ...

class Run:
    ended: bool
    plan_time: float
    time: float
    summary: Dict[str, str]
    log_table: Tuple[List[str], np.ndarray]
    landings: Dict[str, Any]
    readings: Dict[str, Any]
    commands: np.ndarray
    zmp: Dict[str, np.ndarray]
    qpos: np.ndarray
    qvel: np.ndarray
    act: np.ndarray
    ctrl: np.ndarray
    xfrc_applied: np.ndarray
    def __init__(self, scenario: Scenario, setup: LoopSetup, collocation: str, zmp_ends: str, vertical: str,
                 horizon: int, log_every: int) -> None: ...
    def step(self, n: int) -> bool: ...  # n < 0: to the end
    def outcome(self) -> Tuple[Dict[str, str], Dict[str, Any], List[Dict[str, Any]]]: ...
    def push(self, body: str, force: np.ndarray, duration: float) -> None: ...
    def copy_model(self) -> int: ...
    def plan(self) -> Plan: ...
