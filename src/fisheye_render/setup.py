from glob import glob

from setuptools import find_packages, setup

package_name = "fisheye_render"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/config", glob("config/*.yaml")),
        ("share/" + package_name + "/pov", glob("pov/*.inc")),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="Corridor fisheye team",
    maintainer_email="dev@corridor-fisheye.invalid",
    description="POV-Ray corridor world and the downward equidistant fisheye camera.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            'render_node = fisheye_render.node:main',
            'render_frame = fisheye_render.render_frame:main',
        ],
    },
)
