"""A fixed-length FIFO: what goes in comes out ``cycles`` calls later."""

from __future__ import annotations

from collections import deque
from typing import Generic, TypeVar

T = TypeVar("T")


class DelayLine(Generic[T]):
    """Delay by a whole number of control cycles; ``cycles = 0`` passes values through."""

    def __init__(self, cycles: int, initial: T) -> None:
        if cycles < 0:
            raise ValueError(f"cycles must be >= 0, got {cycles}")
        self.cycles = cycles
        self._fifo: deque[T] = deque([initial] * cycles)

    def push(self, value: T) -> T:
        """Insert ``value`` and return the value inserted ``cycles`` pushes ago."""
        if self.cycles == 0:
            return value
        self._fifo.append(value)
        return self._fifo.popleft()

    def fill(self, value: T) -> None:
        self._fifo = deque([value] * self.cycles)
