from setuptools import find_packages, setup

package_name = "fisheye_camera"

setup(
    name=package_name,
    version="0.2.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/config", ["config/run.yaml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="Corridor fisheye team",
    maintainer_email="dev@corridor-fisheye.invalid",
    description="The equidistant fisheye camera model, its mount on the vehicle, and the wire contract's shared names (topics, QoS, status names, stamps).",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
        ],
    },
)
