from glob import glob

from setuptools import find_packages, setup

package_name = "corridor_bringup"

setup(
    name=package_name,
    version="0.2.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/config", glob("config/*.yaml")),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="Corridor fisheye team",
    maintainer_email="dev@corridor-fisheye.invalid",
    description="The run supervisor (sim.sh), the bag recorder and player, and the run report.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "recorder_node = corridor_bringup.recorder_node:main",
            "run_report = corridor_bringup.run_report:main",
            "bag_player = corridor_bringup.bag_player:main",
            "foxglove_node = corridor_bringup.foxglove_node:main",
        ],
    },
)
