# The problem set's pre-commit configuration, as docs/ci.md writes it.
repos:
  - repo: https://github.com/OWNER/fbdcheck
    rev: v0.1.0
    hooks:
      - id: fbdcheck-lint
