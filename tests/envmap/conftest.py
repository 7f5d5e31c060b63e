import numpy as np
import pytest


@pytest.fixture(scope="session")
def mgl():
    """The shared standalone moderngl context of glenv.envmap.gpu (skips without EGL)."""
    from glenv.envmap import gpu

    try:
        return gpu.get_context()
    except Exception as e:  # moderngl raises plain Exception when no EGL device is found
        pytest.skip(f"no moderngl/EGL context here: {e}")


@pytest.fixture
def rng():
    return np.random.default_rng(20261213)
