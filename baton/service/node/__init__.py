"""The planner's Zenoh node (``baton serve``): see ``baton/service/node/node.py`` for the protocol."""

from baton.service.node.node import PlannerNode, default_planner_factory, serve
from baton.service.node.settings import NodeSettings

__all__ = ["NodeSettings", "PlannerNode", "default_planner_factory", "serve"]
