# pre-commit hooks (https://pre-commit.com), used from a problem set's repository as
# docs/ci.md shows. Both look only at YAML files under problems/, keys/, homework/ or
# submissions/ (never at .pre-commit-config.yaml or .github/ workflows, which are YAML
# but no problems); a repository that keeps them elsewhere sets its own `files:`.
- id: fbdcheck-lint
  name: fbdcheck lint (problem keys are well posed and verify)
  description: Lint problem keys — valid, units consistent, enough equations, solution verified.
  entry: fbdcheck lint --format parsable
  language: python
  types: [yaml]
  files: ^(problems|keys|homework|submissions)/
  exclude: (^|/)\.
- id: fbdcheck-check
  name: fbdcheck check (a student's equations against their diagram)
  description: Check free-body diagrams and equations of motion in the staged problem files.
  entry: fbdcheck check
  language: python
  types: [yaml]
  files: ^(problems|keys|homework|submissions)/
  exclude: (^|/)\.
