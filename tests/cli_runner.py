"""Run a command-line module's ``main`` in the test process."""

import pytest


def run_main(main, argv, capsys):
    """Call ``main(argv)`` and return ``(exit code, stdout, non-blank stderr lines)``; a
    ``main`` that returns without exiting counts as exit code 0."""
    with pytest.raises(SystemExit) as exit_info:
        main(argv)
        raise SystemExit(0)
    out, err = capsys.readouterr()
    return exit_info.value.code, out, [line for line in err.splitlines() if line.strip()]
