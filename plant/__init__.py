"""Python port of the pneumatic-muscle arm: valves, chambers, McKibben muscles, joint and PD.

``import plant`` registers the Gymnasium environment ``PamArm-v0`` (:class:`plant.env.PamArmEnv`).
"""
import gymnasium as _gymnasium

from plant.disturbance import Disturbance
from plant.errors import ParameterError, PlantDivergedError
from plant.pd import PDController, PDParams
from plant.system import PamArm, PlantParams, step
from plant.trajectory import Trajectory

if "PamArm-v0" not in _gymnasium.registry:
    _gymnasium.register(id="PamArm-v0", entry_point="plant.env:PamArmEnv",
                        max_episode_steps=10_000)

__all__ = ["Disturbance", "ParameterError", "PlantDivergedError", "PDController", "PDParams", "PamArm",
           "PlantParams", "Trajectory", "step"]
