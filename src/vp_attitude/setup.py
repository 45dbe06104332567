from glob import glob

from setuptools import find_packages, setup

package_name = "vp_attitude"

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
    description="Camera attitude from the vanishing points of a Manhattan world in fisheye images.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            'vp_attitude_node = vp_attitude.node:main',
            'estimate = vp_attitude.estimate_cli:main',
            'tune = vp_attitude.tune:main',
        ],
    },
)
