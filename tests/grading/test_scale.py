"""Grading at scale (issue 14, item 6): records stream through a spool on disk, a regrade
served wholly from the store derives nothing (and imports no sympy), and the Dask path
shares the store and reads the files itself where it shares the file system."""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys

from click.testing import CliRunner

from fbdcheck.cli import main
from fbdcheck.grading import Grader, Options, ResultStore, find_submissions, grade
from fbdcheck.grading.batch import graded
from fbdcheck.grading.spool import IDENTITY, INDEX, RecordSpool
from tests.grading.test_grading import KEY, SUBMISSIONS, make_class


def cli(*args: object):
    return CliRunner().invoke(main, ["grade", *map(str, args)], catch_exceptions=False)


def test_the_records_stay_on_disk_and_only_their_identities_in_memory(tmp_path):
    subs = make_class(tmp_path / "subs")
    grader = Grader.load(KEY, Options())
    with graded(grader, find_submissions([str(subs)])) as records:
        assert sorted(records.students) == sorted(SUBMISSIONS)
        for identity in records.identities:  # what the parent holds per submission
            assert set(identity) <= {*IDENTITY, INDEX, "id_kind", "submitters"}
        streamed = list(records)
        assert {"result", "parts"} <= set(streamed[0])  # read back whole, one at a time
    assert streamed == grade(grader, find_submissions([str(subs)]))


def test_a_spool_gives_its_records_in_the_order_asked():
    spool = RecordSpool()
    for i, name in enumerate(["carol", "alice", "bob"]):
        spool.put(i, {"student": name, "path": f"{name}.yaml", "big": "x" * 1000})
    order = sorted((spool.identity(i) for i in range(3)), key=lambda r: r["student"])
    order[0]["student"] = "alice (renamed)"
    records = spool.records(order)
    assert [r["student"] for r in records] == ["alice (renamed)", "bob", "carol"]
    assert records[2]["big"] == "x" * 1000 and len(records) == 3
    records.close()


def test_a_regrade_served_from_the_store_never_derives_the_key(tmp_path, monkeypatch):
    subs = make_class(tmp_path / "subs")
    out = tmp_path / "grades.csv"
    assert cli(KEY, subs, "-o", out).exit_code == 0
    first = out.read_bytes()

    def no_derivation(*args, **kwargs):
        raise AssertionError("the key was derived for a regrade served from the store")

    monkeypatch.setattr("fbdcheck.derivation.load_key", no_derivation)
    assert cli(KEY, subs, "-o", out).exit_code == 0
    assert out.read_bytes() == first
    (subs / "bob" / "hw3.yaml").write_text(KEY.read_text())  # one changed: now it must derive
    result = cli(KEY, subs, "-o", out)
    assert result.exit_code == 3 and "the key was derived" in result.output


def test_a_regrade_served_from_the_store_imports_no_sympy(tmp_path):
    subs = make_class(tmp_path / "subs")
    out = tmp_path / "grades.csv"
    assert cli(KEY, subs, "-o", out).exit_code == 0
    probe = (
        "import sys\nfrom fbdcheck.cli import main\n"
        "try:\n    main(sys.argv[1:])\nexcept SystemExit:\n    pass\n"
        "print(sorted(m for m in ('sympy', 'flint', 'fbdcheck.mechanics', 'fbdcheck.check')"
        " if m in sys.modules), file=sys.stderr)\n"
    )
    run = subprocess.run(
        [sys.executable, "-c", probe, "grade", str(KEY), str(subs), "-o", str(out)],
        capture_output=True,
        text=True,
        check=True,
    )
    assert run.stderr.strip().splitlines()[-1] == "[]", run.stderr


def test_a_changed_key_is_derived_again(tmp_path):
    subs = make_class(tmp_path / "subs")
    key = tmp_path / "key.yaml"
    key.write_text(KEY.read_text())
    store = tmp_path / "store.sqlite"
    options = Options()
    with ResultStore(store) as s:
        grade(Grader.load(key, options, store=s), find_submissions([str(subs)]), s)
        assert Grader.load(key, options, store=s).derived is None  # known: not derived
        key.write_text(KEY.read_text() + "# a new comment\n")
        assert Grader.load(key, options, store=s).derived is not None  # new bytes: derived


def test_the_dask_path_uses_the_store_and_reads_shared_files_itself(tmp_path, monkeypatch):
    from dask.distributed import LocalCluster

    from fbdcheck.grading import cluster

    subs = make_class(tmp_path / "subs")
    submissions = find_submissions([str(subs)])
    grader = Grader.load(KEY, Options(jobs=2))
    sent = []
    rounds = cluster._rounds

    def recorded(client, as_completed, g, todo, with_bytes):
        sent.append((len(todo), with_bytes))
        return rounds(client, as_completed, g, todo, with_bytes)

    monkeypatch.setattr(cluster, "_rounds", recorded)
    with ResultStore(tmp_path / "store.sqlite") as store:
        with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=":0") as c:
            remote = cluster.grade_on_cluster(c.scheduler_address, grader, submissions, store)
            assert sent == [(len(submissions), False), (0, True)]  # by path only: shared disk
            again = cluster.grade_on_cluster(c.scheduler_address, grader, submissions, store)
        assert len(sent) == 2  # the second run came wholly from the store
    local = grade(grader, submissions)
    assert json.dumps(remote, sort_keys=True) == json.dumps(local, sort_keys=True)
    assert json.dumps(again, sort_keys=True) == json.dumps(local, sort_keys=True)


def test_a_worker_that_cannot_read_a_file_as_the_parent_did_asks_for_its_bytes(tmp_path):
    from fbdcheck.grading import cluster

    path = tmp_path / "alice.yaml"
    path.write_text(KEY.read_text())
    good = hashlib.sha256(path.read_bytes()).hexdigest()
    g = Grader.load(KEY, Options())
    items = [
        ("alice", str(path), None, good),  # the same file: read by the worker
        ("bob", str(tmp_path / "elsewhere.yaml"), None, good),  # not on this disk
        ("carol", str(path), None, "0" * 64),  # changed since the parent read it
        ("dave", str(tmp_path / "gone.yaml"), path.read_bytes(), good),  # sent whole
    ]
    answers = cluster.grade_remote((g.key_path, g.key_bytes, None, g.options, items))
    assert [cluster.UNREACHED in a for a in answers] == [False, True, True, False]
    assert answers[0]["score"] == answers[3]["score"] == answers[0]["max"]
