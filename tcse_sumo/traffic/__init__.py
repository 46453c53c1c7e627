"""Traffic from SUMO: finding SUMO, stepping it in lockstep, reading network geometry.

Public API
----------
VehicleStates : the vehicles present after one step (tcse_sumo conventions)
SumoConfig, TrafficSimulation : SUMO inputs and the lockstep simulation (libsumo / traci)
RoadNetwork, load_network : lane and junction geometry of a ``.net.xml``
sumo_home, binary, tool, sumo_env : the SUMO installation of the eclipse-sumo package
"""

from .binaries import binary, sumo_env, sumo_home, tool
from .network import RoadNetwork, load_network, sumocfg_xml
from .simulation import SumoConfig, TrafficSimulation
from .states import VehicleStates

__all__ = [
    "VehicleStates",
    "SumoConfig",
    "TrafficSimulation",
    "RoadNetwork",
    "load_network",
    "sumocfg_xml",
    "sumo_home",
    "binary",
    "tool",
    "sumo_env",
]
