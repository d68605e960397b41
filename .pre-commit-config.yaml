# Checks before each commit, with the tools of the project's own environment (.venv, made by
# `make setup`): every hook is local, so pre-commit downloads nothing. Install the git hook
# once with `.venv/bin/pre-commit install`; run them all with `.venv/bin/pre-commit run -a`.
# The tests are not a hook (minutes, not seconds): run `make quick` or `make test`.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff (style and lint)
        language: system
        entry: .venv/bin/ruff check
        types: [python]
        files: ^(afc_studio|tests|benchmarks)/
      - id: mypy
        name: mypy (strict packages)
        language: system
        entry: .venv/bin/mypy afc_studio/project afc_studio/engine afc_studio/evaluate afc_studio/calibrate
        pass_filenames: false
        files: ^afc_studio/.*\.py$
      - id: lint-imports
        name: import contracts (layers, Qt only in afc_studio.qt)
        language: system
        entry: .venv/bin/lint-imports
        pass_filenames: false
        files: ^(afc_studio/.*\.py|pyproject\.toml)$
