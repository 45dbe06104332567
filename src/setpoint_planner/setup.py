from glob import glob

from setuptools import find_packages, setup

package_name = "setpoint_planner"

setup(
    name=package_name,
    version="0.1.0",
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
    description="Corridor setpoints from the vanishing-point attitude (seed eqs. 4.1, 4.2).",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            'planner_node = setpoint_planner.node:main',
        ],
    },
)
