"""FARM_FIELD's pure helpers (issue 12): the sub-folder names of EXPORT_FOLDER."""

from __future__ import annotations

from coverage_planner.core.season import farm_folders


def test_farm_folders_are_safe_distinct_names_in_farm_order():
    got = farm_folders(["west", "West", "a/b", "a_b", "CON", "", " x. ", "lpt1.txt", "北", 'q?"<>|*:'])
    assert got == {"west": "west", "West": "West_2", "a/b": "a_b", "a_b": "a_b_2", "CON": "farm_CON", "": "farm_",
                   " x. ": "x", "lpt1.txt": "farm_lpt1.txt", "北": "北", 'q?"<>|*:': "q_______"}
    assert len({v.casefold() for v in got.values()}) == len(got)  # distinct, letter case ignored
