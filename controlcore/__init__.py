"""taskbench's numerical core: robots, task-space solver, controllers, skills, simulation, runtime.

Pure library code: no web framework and no threads of its own.
"""

__version__ = "0.1.0"
