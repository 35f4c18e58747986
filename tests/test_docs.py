"""The documentation: the configuration reference is current, every key is described, no session
numbers in the tree, and the README is short and names the two commands."""
import os
import subprocess
import sys

from gesc import config_doc

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def test_configuration_reference_is_current():
    """docs/configuration.md is what `python -m gesc.config_doc` writes from the schema now."""
    with open(config_doc.DOC_PATH, encoding="utf-8") as fh:
        committed = fh.read()
    expected = config_doc.render(config_doc.load_schema())
    assert committed == expected, "docs/configuration.md is not current: run `make docs`"
    # and the command's check says the same
    rc = subprocess.run([sys.executable, "-m", "gesc.config_doc", "--check"], cwd=REPO,
                        capture_output=True, text=True).returncode
    assert rc == 0


def test_every_page_table_is_its_data():
    """Each table block of README.md and docs/ is what `python -m analysis.doc_tables` makes from docs/data/."""
    from analysis import doc_tables
    assert doc_tables.main(["--check"]) == 0, "a page's table differs from docs/data/: run `make docs`"


def test_a_stale_page_table_is_found_and_rewritten(tmp_path):
    from analysis import doc_tables
    page = tmp_path / "page.md"
    page.write_text("text\n<!-- data:t -->\nold\n<!-- /data:t -->\nmore\n", encoding="utf-8")
    tables = {"t": lambda: "| a |\n|---|\n| 1 |\n"}
    new = doc_tables.render(page.read_text(encoding="utf-8"), tables)
    assert new == "text\n<!-- data:t -->\n| a |\n|---|\n| 1 |\n<!-- /data:t -->\nmore\n"
    assert doc_tables.render(new, tables) == new
    import pytest
    with pytest.raises(KeyError, match="no table named 'u'"):
        doc_tables.render("<!-- data:u -->\nx\n<!-- /data:u -->\n", tables)


def test_config_doc_check_fails_on_a_stale_page(tmp_path):
    stale = tmp_path / "configuration.md"
    stale.write_text("# an old page\n", encoding="utf-8")
    assert config_doc.main(["--check", "--out", str(stale)]) == 1
    assert config_doc.main(["--out", str(stale)]) == 0
    assert config_doc.main(["--check", "--out", str(stale)]) == 0


def test_every_schema_property_has_a_description():
    missing = config_doc.missing_descriptions(config_doc.load_schema())
    assert not missing, "schema properties without a description: %s" % ", ".join(missing)


def test_every_config_key_is_in_the_reference():
    """Each key of config.yaml's sections appears in the generated page."""
    import yaml
    with open(os.path.join(REPO, "config.yaml"), encoding="utf-8") as fh:
        cfg = yaml.safe_load(fh)
    text = config_doc.render(config_doc.load_schema())
    for section, body in cfg.items():
        if section in ("cases", "scales") or not isinstance(body, dict):
            assert "`%s`" % section in text, "%s is not in docs/configuration.md" % section
            continue
        for key in body:
            assert "`%s.%s`" % (section, key) in text, "%s.%s is not in docs/configuration.md" % (section, key)


def test_no_session_numbers_in_the_tree():
    """History is git's and CHANGELOG.md's: no line of the tree names a numbered session."""
    # --untracked: new files count before they are committed (.gitignore'd ones do not)
    out = subprocess.run(["git", "grep", "--untracked", "-n", "-i", "-E", "session [0-9]|sessions [0-9]", "--", ".",
                          ":(exclude)CHANGELOG.md"], cwd=REPO, capture_output=True, text=True)
    assert out.returncode in (0, 1), out.stderr     # 1: nothing found
    assert out.stdout == "", "lines naming a session:\n" + out.stdout


def test_readme_is_short_and_names_the_two_commands():
    with open(os.path.join(REPO, "README.md"), encoding="utf-8") as fh:
        text = fh.read()
    assert len(text.splitlines()) <= 200
    assert "make study" in text
    assert "make test" in text
