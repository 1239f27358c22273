"""Shared fixtures of the Python binding tests: a small generated dataset and the shipped model.

ctest sets FEWGRASP_CLI, FEWGRASP_MAPS_REFERENCE, FEWGRASP_SOURCE_DIR and PYTHONPATH
(tests/python/CMakeLists.txt)."""
import os
import pathlib
import subprocess

import pytest


def _env(name):
    value = os.environ.get(name)
    if not value:
        pytest.fail(f"{name} is not set; run these tests through ctest (ctest --test-dir build -R PythonBindings)")
    return value


@pytest.fixture(scope="session")
def source_dir():
    return pathlib.Path(_env("FEWGRASP_SOURCE_DIR"))


@pytest.fixture(scope="session")
def checkpoint(source_dir):
    return source_dir / "plugins" / "policy" / "igml" / "models" / "igml_p.pt"


@pytest.fixture(scope="session")
def dataset_dir(tmp_path_factory, source_dir):
    out = tmp_path_factory.mktemp("python_world") / "dataset"
    subprocess.run([_env("FEWGRASP_CLI"), "-q", "dataset", "generate",
                    str(source_dir / "tests" / "python" / "python_world.yaml"), "--out", str(out)],
                   check=True)
    return out


@pytest.fixture(scope="session")
def maps_reference():
    return _env("FEWGRASP_MAPS_REFERENCE")
