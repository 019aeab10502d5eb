# Hooks for contributors: pip install pre-commit && pre-commit install
# Each runs the tool of your environment (pip install -e '.[test]'), so no download
# is needed and the versions are those pyproject.toml allows.
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: ruff check --force-exclude
        language: system
        types: [python]
      - id: ruff-format
        name: ruff format
        entry: ruff format --check --force-exclude
        language: system
        types: [python]
      - id: mypy
        name: mypy
        entry: mypy
        language: system
        types: [python]
        pass_filenames: false
      - id: fbdcheck-lint
        name: fbdcheck lint (the shipped problems)
        entry: fbdcheck lint --strict
        language: system
        files: ^(problems|src/fbdcheck/templates)/.*\.ya?ml$
      - id: regenerated
        name: generated files are current
        entry: python tools/regenerate.py --check --skip benchmarks/corpus/cases.json
        language: system
        pass_filenames: false
        files: ^(src/fbdcheck/(lint|feedback|scene)/|src/fbdcheck/schema\.py|docs/(format|feedback|checks)\.md)
