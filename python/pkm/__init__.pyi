from ._pkm import (
    Error as Error,
    InvalidInput as InvalidInput,
    Machine as Machine,
    StiffnessResult as StiffnessResult,
    Unreachable as Unreachable,
    __version__ as __version__,
    builtin_names as builtin_names,
    builtin_text as builtin_text,
    fe_check as fe_check,
    machining_states as machining_states,
)

STATUS: dict[int, str]
