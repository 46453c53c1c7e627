"""SUMO network files of the traffic stage: the road geometry of a ``.net.xml`` (read by
:mod:`tcse_sumo.sumofiles`, which the report uses too) and a minimal ``.sumocfg`` writer."""

from __future__ import annotations

from ..sumofiles import RoadNetwork, load_network

__all__ = ["RoadNetwork", "load_network", "sumocfg_xml"]


def sumocfg_xml(net_file: str, route_files: list[str], additional_files: list[str] = ()) -> str:
    """Text of a minimal ``.sumocfg`` naming a net, route files and additional files.

    The step length, seed and end time are not in the file: the simulator passes them on the
    command line (``--step-length``, ``--seed``), so one configuration serves every run.
    """
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
        'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">',
        "    <input>",
        f'        <net-file value="{net_file}"/>',
        f'        <route-files value="{",".join(route_files)}"/>',
    ]
    if additional_files:
        lines.append(f'        <additional-files value="{",".join(additional_files)}"/>')
    lines += ["    </input>", "    <time>", '        <begin value="0"/>', "    </time>",
              "</configuration>", ""]
    return "\n".join(lines)

