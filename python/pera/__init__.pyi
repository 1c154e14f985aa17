# Type stubs of the package pera (docs/python.md): the compiled part (pera._pera) and the Python
# part (__init__.py) as one module.
import os
from typing import Any, Literal, Mapping, Optional, Sequence, Union

import numpy
import numpy.typing

__version__: str

PathLike = Union[str, os.PathLike[str]]
Vector = Union[Sequence[float], numpy.typing.NDArray[numpy.float64]]
Status = Literal["completed", "failed", "interrupted"]

class Scenario:
    """A validated, compiled scenario (load_scenario, load_scenario_text, load_scenario_mapping,
    Scenario.with_overrides)."""
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def duration(self) -> float: ...
    @property
    def control_period(self) -> float: ...
    @property
    def dof(self) -> int: ...
    @property
    def ticks(self) -> int: ...
    @property
    def decimation(self) -> int: ...
    @property
    def settle_time(self) -> float: ...
    @property
    def torque_limits(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def q0(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def joint_names(self) -> list[str]:
        """The robot's joint names, joint 0 first (the URDF's; the PERA's for the paper's
        model)."""
    @property
    def plant_type(self) -> str: ...
    @property
    def controller_type(self) -> str: ...
    @property
    def columns(self) -> list[str]:
        """trajectory.csv's column names, in order."""
    @property
    def overrides(self) -> list[str]:
        """The overrides applied to the file or text, in order, as `pera run --set` text."""
    @property
    def yaml(self) -> str:
        """The scenario as run (scenario.yaml of a run folder)."""
    def with_overrides(self, overrides: dict[str, Any]) -> Scenario:
        """A new Scenario: this one's file or text with these overrides after its own; no file
        is read again and only what they change is compiled again."""

class Run:
    """What run() returns."""
    @property
    def trajectory(self) -> dict[str, numpy.typing.NDArray[numpy.float64]]:
        """trajectory.csv's column name -> numpy array of the recorded rows (joints numbered
        from 1 in the names: q1..qn)."""
    @property
    def summary(self) -> dict[str, Any]:
        """summary.yaml as a dict (per-joint lists indexed from 0)."""
    @property
    def summary_yaml(self) -> str: ...
    @property
    def status(self) -> Status: ...
    @property
    def wall_time_s(self) -> float: ...
    @property
    def joint_names(self) -> list[str]:
        """Joint i is column q{i+1}_rad and list entry [i]."""
    def to_pandas(self) -> Any:
        """The trajectory as a pandas.DataFrame; attrs['joint_names'] holds the joint names."""

class Controller:
    """The control law on its own: update(t, q) -> (torque, status)."""
    def __init__(self, scenario: Scenario) -> None: ...
    @staticmethod
    def from_urdf(urdf: PathLike, *, trajectory: Mapping[str, Any],
                  gains: Optional[Literal["auto"]] = None, alpha: Optional[Vector] = None,
                  beta: Optional[Vector] = None, K_I: Optional[Vector] = None,
                  K_c: Optional[Vector] = None, R_c: Optional[Vector] = None,
                  bandwidth: Optional[float] = None, torque_limits: Optional[Vector] = None,
                  x_c0: Optional[Vector] = None, q0: Optional[Vector] = None,
                  control_period: Optional[float] = None, duration: float = 10.0,
                  gravity: float = 9.81) -> Controller:
        """The paper's law on a URDF robot's rigid-body model, any trajectory type, the gains
        given or gains='auto'."""
    def update(self, t: float, q: Vector) -> tuple[numpy.typing.NDArray[numpy.float64], str]: ...
    def reset(self) -> None: ...
    def desired(self, t: float) -> dict[str, numpy.typing.NDArray[numpy.float64]]: ...
    @property
    def dof(self) -> int: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def gains(self) -> dict[str, numpy.typing.NDArray[numpy.float64]]: ...
    @property
    def x_c(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def command(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def error(self) -> numpy.typing.NDArray[numpy.float64]: ...
    @property
    def clamped(self) -> list[bool]: ...
    @property
    def fault(self) -> bool: ...

class SweepTable(dict[str, Any]):
    """sweep()'s table: column -> numpy array (numbers) or list, one entry a run."""
    joint_names: list[str]
    @property
    def columns(self) -> list[str]: ...
    def to_pandas(self) -> Any: ...

def load_scenario(path: PathLike, overrides: Optional[dict[str, Any]] = None) -> Scenario:
    """Loads, validates and compiles a scenario file; overrides as `pera run --set`."""
def load_scenario_text(text: str, overrides: Optional[dict[str, Any]] = None,
                       source: str = "<text>") -> Scenario:
    """A scenario from YAML text."""
def load_scenario_mapping(mapping: Mapping[str, Any], overrides: Optional[dict[str, Any]] = None,
                          source: str = "<mapping>") -> Scenario:
    """A scenario from a mapping of sections, as a file holds them."""
def run(scenario: Scenario) -> Run:
    """Runs the scenario in memory, the GIL released."""
def read_trajectory(path: PathLike) -> dict[str, numpy.typing.NDArray[numpy.float64]]:
    """A run folder's trajectory.csv or trajectory.npy as run().trajectory is."""
def sweep(scenario: Scenario, parameters: Mapping[str, Sequence[Any]], *,
          threads: int = 0) -> SweepTable:
    """Runs the grid of parameters over the scenario; the table of its runs."""
def build_counts() -> dict[str, int]:
    """The expensive builds this process made (robot_models, target_trajectories,
    inverse_kinematics, gain_designs, certificates)."""
def data_dir() -> str:
    """The folder of the module's data (assets/pera, configs/)."""
