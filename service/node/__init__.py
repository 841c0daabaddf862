"""The planner's Zenoh node (``baton serve``): see ``service/node/node.py`` for the protocol."""

from service.node.node import PlannerNode, default_planner_factory, serve
from service.node.settings import NodeSettings

__all__ = ["NodeSettings", "PlannerNode", "default_planner_factory", "serve"]
