"""Find the submissions: files, folders and globs, in the layouts LMS exports use.

- a file: the student is the file's name (``alice.yaml`` → ``alice``);
- a folder of files: one submission per file (Canvas names files per student);
- a folder of folders, each holding one problem file (Gradescope and Canvas
  exports): the student is the folder's name;
- a glob (``subs/*/hw3.yaml``): each match, as a file.

A ``student:`` field in the file, if present, names the student instead.
"""

from __future__ import annotations

import glob
from dataclasses import dataclass
from pathlib import Path

PATTERNS = ("*.yaml", "*.yml")


@dataclass(frozen=True)
class Submission:
    student: str
    path: str


class NoSubmissions(ValueError):
    pass


def problem_files(folder: Path) -> list[Path]:
    return sorted({p for pattern in PATTERNS for p in folder.rglob(pattern) if p.is_file()})


def find_submissions(arguments: list[str], exclude: set[Path] = frozenset()) -> list[Submission]:
    """The submissions named by files, folders and globs, sorted by student.

    ``exclude`` leaves out files such as the key itself, if it sits among them.
    """
    found: list[Submission] = []
    for argument in arguments:
        path = Path(argument)
        if path.is_dir():
            files = [p for p in problem_files(path) if p.resolve() not in exclude]
            per_folder: dict[str, list[Path]] = {}
            for f in files:
                parts = f.relative_to(path).parts
                per_folder.setdefault(parts[0] if len(parts) > 1 else "", []).append(f)
            for folder, group in per_folder.items():
                for f in group:
                    if folder and len(group) == 1:
                        student = folder
                    else:
                        student = str(f.relative_to(path).with_suffix(""))
                    found.append(Submission(student, str(f)))
        elif path.is_file():
            found.append(Submission(path.stem, str(path)))
        elif any(c in argument for c in "*?["):
            matches = sorted(Path(m) for m in glob.glob(argument, recursive=True))
            found += [Submission(m.stem, str(m)) for m in matches if m.is_file()]
        else:
            raise NoSubmissions(f"{argument}: no such file or folder")
    return sorted(found, key=lambda s: (s.student, s.path))
