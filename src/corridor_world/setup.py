from glob import glob

from setuptools import find_packages, setup

package_name = "corridor_world"

setup(
    name=package_name,
    version="0.2.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/scenes", glob("scenes/*.yaml")),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="Corridor fisheye team",
    maintainer_email="dev@corridor-fisheye.invalid",
    description="The corridor world: the scene files and their geometry (walls, free space, clearances), "
    "read by the simulator, the renderer and the planner.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
        ],
    },
)
