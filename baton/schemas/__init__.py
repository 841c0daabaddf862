"""Baton's data models: database records, wire messages, cartesian plans, scene bindings.

This package imports nothing else of Baton's; every other package may import it.
"""
