# The problem set's workflow, as docs/ci.md writes it (the tests check the hooks leave
# this file alone: `on:` is no problem-file key).
name: problems
on: [push, pull_request]
jobs:
  lint:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with: {python-version: "3.11"}
      - run: pip install "fbdcheck @ git+https://github.com/OWNER/fbdcheck@v0.1.0"
      - run: fbdcheck lint problems/ --strict
