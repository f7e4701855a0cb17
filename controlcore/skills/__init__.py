"""Skills and programs."""

from controlcore.skills.move_to import MoveToSkill
from controlcore.skills.program import MoveToProgram, PoseTarget, Program, Tolerance, check_program
from controlcore.skills.skill import Skill, SkillStatus, TickContext, TickResult

__all__ = [
    "MoveToProgram",
    "MoveToSkill",
    "PoseTarget",
    "Program",
    "Skill",
    "SkillStatus",
    "TickContext",
    "TickResult",
    "Tolerance",
    "check_program",
]
