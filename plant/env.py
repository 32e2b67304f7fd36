"""Gymnasium environment ``PamArm-v0``: the pneumatic-muscle arm tracking a sine.

A thin shell around :class:`plant.system.PamArm`; one ``step`` is one control tick.
"""
from __future__ import annotations

import math

import gymnasium as gym
import numpy as np

from plant.errors import ParameterError
from plant.system import PamArm, PlantParams
from plant.trajectory import Trajectory


class PamArmEnv(gym.Env):
    """Track a sinusoidal joint angle with the antagonistic pneumatic-muscle arm.

    ## Action Space
    ``Box(-1, 1, (1,), float32)``: the pressure difference command scaled by
    ``max_pressure_difference_pa``: ``u = action * u_max`` [Pa], so ``P1* = P0 + u``,
    ``P2* = P0 - u``. Positive actions turn the arm towards positive angles.

    ## Observation Space
    ``Box(6,)`` float32, SI units (values clipped to the bounds):

    | index | observation           | unit  | bounds                          |
    |-------|-----------------------|-------|---------------------------------|
    | 0     | joint angle           | rad   | +-pi                            |
    | 1     | angular velocity      | rad/s | +-100                           |
    | 2     | gauge pressure 1      | Pa    | [-atmosphere, 1.5 supply]       |
    | 3     | gauge pressure 2      | Pa    | [-atmosphere, 1.5 supply]       |
    | 4     | desired angle         | rad   | +-pi                            |
    | 5     | desired velocity      | rad/s | +-100                           |

    ## Rewards
    ``-(desired angle - angle)^2`` [rad^2] per step.

    ## Starting State
    At rest at ``offset + U(-initial_angle_noise_rad, +initial_angle_noise_rad)`` (drawn from
    the seeded ``np_random``), pressures as the plant's ``start_pressures`` says (by default both
    at the P0 set points; ``holding``: the set points that hold that angle); the reference starts
    at phase 0.

    ## Episode End
    Never terminates; ``gymnasium.make("PamArm-v0")`` truncates after 10,000 steps (10 s).

    ## Arguments
    ``plant_params`` (:class:`PlantParams`), ``dt_s`` (control tick [s], exposed as
    ``env.unwrapped.dt``), ``trajectory`` (the reference, a :class:`plant.trajectory.Trajectory`;
    default the 20 deg / 0.5 Hz sine; its ``duration_s`` is not used, the episode never ends by
    itself), ``max_pressure_difference_pa`` (action scale; defaults to the smaller of P0 and
    supply - P0), ``initial_angle_noise_rad``.
    """

    metadata = {"render_modes": []}

    def __init__(self, plant_params: PlantParams | None = None, dt_s: float = 1e-3,
                 trajectory: Trajectory | None = None,
                 max_pressure_difference_pa: float | None = None,
                 initial_angle_noise_rad: float = 0.02):
        params = PlantParams() if plant_params is None else plant_params
        self.arm = PamArm(params, dt_s=dt_s)
        self.dt = self.arm.dt_s
        p0 = params.pressure_controller.mean_pressure_gauge_pa
        supply = params.valve.supply_pressure_gauge_pa
        if max_pressure_difference_pa is None:
            max_pressure_difference_pa = min(p0, supply - p0)
        if not max_pressure_difference_pa > 0:
            raise ParameterError([("max_pressure_difference_pa",
                                   f"must be > 0 Pa, got {max_pressure_difference_pa!r}")])
        self.max_pressure_difference_pa = float(max_pressure_difference_pa)
        self.trajectory = Trajectory() if trajectory is None else trajectory
        self.initial_angle_noise_rad = float(initial_angle_noise_rad)
        atm = params.chamber.atmospheric_pressure_pa
        high = np.array([math.pi, 100.0, 1.5 * supply, 1.5 * supply, math.pi, 100.0],
                        dtype=np.float32)
        low = np.array([-math.pi, -100.0, -atm, -atm, -math.pi, -100.0], dtype=np.float32)
        self.observation_space = gym.spaces.Box(low=low, high=high, dtype=np.float32)
        self.action_space = gym.spaces.Box(low=-1.0, high=1.0, shape=(1,), dtype=np.float32)

    def _observation(self) -> np.ndarray:
        desired, desired_velocity = self.trajectory.desired(self.arm.time_s)
        p1, p2 = self.arm.pressures_gauge_pa
        obs = np.array([self.arm.angle_rad, self.arm.velocity_rad_s, p1, p2, desired,
                        desired_velocity], dtype=np.float32)
        return np.clip(obs, self.observation_space.low, self.observation_space.high)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        noise = self.initial_angle_noise_rad
        angle = self.trajectory.start_rad + float(self.np_random.uniform(-noise, noise))
        self.arm.reset(angle_rad=angle)
        return self._observation(), {}

    def step(self, action):
        u = float(np.clip(np.asarray(action, dtype=np.float64).reshape(-1)[0], -1.0, 1.0))
        self.arm.tick(u * self.max_pressure_difference_pa)
        obs = self._observation()
        desired, _ = self.trajectory.desired(self.arm.time_s)
        reward = -float((desired - self.arm.angle_rad) ** 2)
        return obs, reward, False, False, {}
