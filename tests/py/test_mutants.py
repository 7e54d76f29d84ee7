"""The mutation runner (tools/mutants.py) cannot lose a mutant quietly: a
mutant whose text is not in its file exactly once fails the run by name,
before anything is built."""


def test_a_mutant_whose_site_is_gone_fails_the_run_by_name(capsys, tool):
    m = tool("mutants")
    built = []

    def build(work, exe):
        built.append(work)
        return ["false"]

    sites = [
        ("lib/src/upr_q.c", "this text is in no file", "x", "test_x", "a mutant whose site moved"),
        ("lib/src/no_such_file.c", "x", "y", "test_y", "a mutant whose file moved"),
    ]
    assert m.run("t", sites, ("lib",), build) == 2
    out = capsys.readouterr().out
    assert "a mutant whose site moved (lib/src/upr_q.c: 0 matches)" in out
    assert "a mutant whose file moved (lib/src/no_such_file.c: no such file matches)" in out
    assert "2 of 2 mutants lost their site" in out
    assert not built  # nothing is built before every site is found
