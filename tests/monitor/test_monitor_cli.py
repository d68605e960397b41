"""``afc-studio monitor serve`` and ``monitor certs``."""

from __future__ import annotations

import os

from afc_studio.cli import main
from afc_studio.monitor.mapping import load_mapping


def test_certs_makes_a_private_key(tmp_path, capsys):
    assert main(["monitor", "certs", "--out", str(tmp_path / "pki"), "--name", "monitor"]) == 0
    key = tmp_path / "pki" / "monitor-key.pem"
    assert key.stat().st_mode & 0o777 == 0o600
    assert (tmp_path / "pki" / "monitor-cert.pem").read_bytes().startswith(b"-----BEGIN CERTIFICATE")
    assert main(["monitor", "certs", "--out", str(tmp_path), "--name", "../x"]) == 2
    assert "--name = '../x'" in capsys.readouterr().err


def test_serve_publishes_and_writes_the_mapping(recording, endpoint, tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("FACE_USER", "steiger")
    monkeypatch.setenv("FACE_PASSWORD", "s3cret-Kette")
    path = recording(seconds=0.2)
    mapping = tmp_path / "face.toml"
    code = main(["monitor", "serve", str(path), "--endpoint", endpoint, "--speed", "0",
                 "--write-mapping", str(mapping), "--user-env", "FACE_USER",
                 "--password-env", "FACE_PASSWORD"])
    err = capsys.readouterr().err
    assert code == 0, err
    assert "published 20 samples" in err and "s3cret" not in err
    loaded = load_mapping(mapping)
    assert loaded.source.endpoint == endpoint and loaded.source.password_env == "FACE_PASSWORD"
    assert len(loaded.signals) == 10 and b"s3cret" not in mapping.read_bytes()


def test_serve_refuses_bad_input(recording, tmp_path, capsys):
    path = recording(seconds=0.2)
    assert main(["monitor", "serve", str(path), "--speed", "-2"]) == 2
    assert "--speed = -2.0" in capsys.readouterr().err
    assert main(["monitor", "serve", str(tmp_path / "none.csv")]) == 2
    assert "none.csv" in capsys.readouterr().err
    assert main(["monitor", "serve", str(path), "--trust", str(path)]) == 2
    assert "--trust needs --certificate" in capsys.readouterr().err
    os.environ.pop("NO_SUCH_USER_VAR", None)
    assert main(["monitor", "serve", str(path), "--user-env", "NO_SUCH_USER_VAR",
                 "--password-env", "NO_SUCH_USER_VAR"]) == 2
    assert "NO_SUCH_USER_VAR" in capsys.readouterr().err
