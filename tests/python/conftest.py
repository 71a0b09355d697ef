"""pytest fixtures: where the sources, the build and its test plugins are.

ctest runs these tests with PYTHONPATH=<build>/python and STICKSLIP_BINARY_DIR=<build>."""
import os
import pathlib

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]
BINARY = pathlib.Path(os.environ.get("STICKSLIP_BINARY_DIR", SOURCE / "build"))


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE


@pytest.fixture(scope="session")
def binary_dir():
    return BINARY


@pytest.fixture(scope="session")
def cli(binary_dir):
    return binary_dir / "src" / "cli" / "stickslip"


@pytest.fixture(scope="session")
def plugin(binary_dir):
    """The path of a test plugin (tests/plugins) by name."""
    return lambda name: str(binary_dir / "test-plugins" / (name + ".so"))


@pytest.fixture(scope="session")
def nominal(source_dir):
    import stickslip

    return stickslip.Scenario.load(source_dir / "scenarios" / "nominal.json")


class DiscretePi:
    """The discrete PI of the sampled-controller tests, as tests/plugins/discrete_pi.c has it."""

    def __init__(self, K_p=637.0, K_i=1880.0, sample_rate_hz=100):
        self.K_p, self.K_i, self.sample_rate_hz = K_p, K_i, sample_rate_hz
        self.integral = 0.0

    def reset(self, design):
        self.integral = 0.0

    def __call__(self, m):
        e = m.omega_ref - m.omega_r
        torque = self.K_p * e + self.K_i * self.integral
        self.integral += e * m.dt_s
        return torque


@pytest.fixture
def discrete_pi():
    return DiscretePi
