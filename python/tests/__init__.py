"""Tests of the sfrdem Python package: /usr/bin/python3 -m unittest discover -s python/tests -t python."""
