"""PamArm-v0: registration, Gymnasium's checker, seeding, units."""
import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import plant  # noqa: F401  (registers PamArm-v0)


def test_check_env_passes():
    env = gymnasium.make("PamArm-v0")
    check_env(env.unwrapped)
    assert env.unwrapped.dt == pytest.approx(1e-3)


def test_same_seed_gives_identical_trajectories():
    def rollout(seed):
        env = gymnasium.make("PamArm-v0")
        obs, _ = env.reset(seed=seed)
        out = [obs]
        rng = np.random.default_rng(seed)
        for _ in range(300):
            obs, reward, terminated, truncated, _ = env.step(
                rng.uniform(-1, 1, size=1).astype(np.float32))
            out.append(np.append(obs, reward))
        return out[0], np.array(out[1:])

    first, second, other = rollout(3), rollout(3), rollout(4)
    np.testing.assert_array_equal(first[0], second[0])
    np.testing.assert_array_equal(first[1], second[1])
    assert not np.array_equal(first[0], other[0])


def test_observation_layout_and_reward():
    env = gymnasium.make("PamArm-v0").unwrapped
    obs, _ = env.reset(seed=0)
    assert abs(obs[0]) <= 0.02 and obs[1] == 0.0
    assert obs[2] == pytest.approx(3e5) and obs[3] == pytest.approx(3e5)
    obs, reward, *_ = env.step(np.array([0.5], dtype=np.float32))
    assert env.arm.setpoints_gauge_pa == pytest.approx((4.5e5, 1.5e5))
    desired = np.radians(20) * np.sin(2 * np.pi * 0.5 * 1e-3)
    assert obs[4] == pytest.approx(desired, rel=1e-6)
    assert reward == pytest.approx(-(desired - env.arm.angle_rad) ** 2)


def test_episode_is_truncated_by_the_registered_time_limit():
    assert gymnasium.spec("PamArm-v0").max_episode_steps == 10_000
