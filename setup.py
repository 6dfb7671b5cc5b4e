"""The package's layout, read by pip (metadata: pyproject.toml) and by catkin_python_setup().

catkin runs this file with ``setup()`` replaced by a recorder that needs ``version``,
``packages`` and ``package_dir`` and checks the version against package.xml's, so those stay
here; the version is read from package.xml, its one source (pyproject.toml declares it dynamic).

A built wheel also carries the data the design card keeps at the repository root: ``build_py``
copies worlds/, configs/ and models/ into ``ros_jackal_ext/_data/``, where
``ros_jackal_ext.paths`` finds them in an install without a checkout. Editable installs skip the
copy: there the checkout itself is found.
"""

import shutil
from pathlib import Path
from xml.etree import ElementTree

from setuptools import find_packages, setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent
DATA_TREES = ("worlds", "configs", "models")
"""Top-level folders that go into the wheel, under ros_jackal_ext/_data/."""
DATA_SUFFIXES = frozenset({".world", ".yaml", ".safetensors", ".md"})
"""What a data tree ships: worlds, configs, path sets, actors and their cards; nothing else that
may lie there (results, editor files)."""


def _not_shipped(folder: str, names: list[str]) -> set[str]:
    """``copytree``'s ignore: hidden entries and files whose suffix is not in DATA_SUFFIXES."""
    return {name for name in names if name.startswith(".")
            or (Path(folder, name).is_file() and Path(name).suffix not in DATA_SUFFIXES)}


class BuildPyWithData(build_py):
    """``build_py`` that adds DATA_TREES to the built package (not for an editable install)."""

    def run(self) -> None:
        """Build the package as usual, then copy the data trees beside it."""
        super().run()
        if self.editable_mode:
            return
        for tree in DATA_TREES:
            target = Path(self.build_lib, "ros_jackal_ext", "_data", tree)
            shutil.copytree(ROOT / tree, target, ignore=_not_shipped, dirs_exist_ok=True)


setup(
    version=ElementTree.parse(ROOT / "package.xml").getroot().findtext("version"),
    packages=find_packages("src"),
    package_dir={"": "src"},
    package_data={"ros_jackal_ext": ["py.typed"]},
    cmdclass={"build_py": BuildPyWithData},
)
