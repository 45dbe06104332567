from glob import glob

from setuptools import find_packages, setup

package_name = "quad_dynamics"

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
    description="Peter Corke's quadrotor model with cascaded PD control, simulated in lockstep with the vision loop.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            'dynamics_node = quad_dynamics.node:main',
            'step_response = quad_dynamics.step_response:main',
        ],
    },
)
