"""What the cell can run by name: the skill library and the programs, built-in and stored."""

from server.catalog.errors import InUseError, ReadOnlyError
from server.catalog.parameters import blame_parameter, program_parameters, with_parameters
from server.catalog.programs import ProgramCatalog, ProgramEntry, document_of, load_builtin_programs
from server.catalog.skills import SkillCatalog

__all__ = [
    "InUseError", "ProgramCatalog", "ProgramEntry", "ReadOnlyError", "SkillCatalog",
    "blame_parameter", "document_of", "load_builtin_programs", "program_parameters",
    "with_parameters",
]  # fmt: skip
