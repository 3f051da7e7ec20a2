# Type stubs of the package wpg (python/wpg/__init__.py).
import os
from typing import Any, Dict, List, Optional, Tuple, Union

import mujoco
import numpy as np

from ._wpg import InputError as InputError, IoError as IoError, Plan as Plan, Scenario as Scenario
from ._wpg import SimulationError as SimulationError

def data_path(relative: str) -> str: ...
def load_scenario(source: Union[str, os.PathLike, Dict[str, Any]], robot: Optional[str] = ...) -> Scenario: ...
def plan(scenario: Scenario, collocation: Optional[str] = ..., zmp_ends: str = ..., vertical: str = ...,
         horizon: int = ...) -> Plan: ...

class Run:
    summary: Dict[str, Any]
    result: Dict[str, Any]
    events: List[Dict[str, Any]]
    log: Dict[str, np.ndarray]
    log_units: Dict[str, str]
    landings: Dict[str, Any]
    @property
    def fell(self) -> bool: ...

def footholds(arrays: Dict[str, np.ndarray]) -> List[Tuple[np.ndarray, str]]: ...

def simulate(scenario: Scenario, collocation: Optional[str] = ..., zmp_ends: str = ..., vertical: str = ...,
             horizon: int = ..., sensors: str = ..., joints: str = ..., controller: Optional[str] = ...,
             model_error: Optional[str] = ..., replan: bool = ..., until: Optional[float] = ...,
             log_every: int = ..., seed: Optional[int] = ...) -> Run: ...

class Simulation:
    model: mujoco.MjModel
    data: mujoco.MjData
    time: float
    plan_time: float
    ended: bool
    readings: Dict[str, Any]
    commands: np.ndarray
    zmp: Dict[str, np.ndarray]
    summary: Dict[str, Any]
    def __init__(self, scenario: Scenario, **options: Any) -> None: ...
    def plan(self) -> Plan: ...
    def step(self, n: int = ...) -> bool: ...
    def sync(self, full: bool = ...) -> None: ...
    def push(self, body: str, force: Any, duration: float) -> None: ...

def load_sweep(directory: Union[str, os.PathLike]) -> Dict[str, Any]: ...
