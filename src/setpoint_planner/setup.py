"""Build script: the package's metadata is declared in setup.cfg."""
from setuptools import setup

setup()
