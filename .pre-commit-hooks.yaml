# pre-commit hooks (https://pre-commit.com): use them from another repository with
#   repos:
#     - repo: <this repository's URL>
#       rev: <a tag or commit>
#       hooks:
#         - id: fbdcheck-lint
- id: fbdcheck-lint
  name: fbdcheck lint (problem keys are well posed and verify)
  description: Lint problem keys — valid, units consistent, squared away, solution verified.
  entry: fbdcheck lint --format parsable
  language: python
  types: [yaml]
- id: fbdcheck-check
  name: fbdcheck check (a student's equations against their diagram)
  description: Check free-body diagrams and equations of motion in the staged problem files.
  entry: fbdcheck check
  language: python
  types: [yaml]
