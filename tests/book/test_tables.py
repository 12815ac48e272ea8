"""rotors.book.tables: the tables a chapter's cell returns, as Markdown and as plain text."""

import pytest

from rotors.book import tables


def test_markdown_escapes_bars_and_states_each_alignment():
    t = tables.table(["name", "value"], [["a|b", "1"]], align=["left", "right"])
    assert t._repr_markdown_().splitlines() == [
        "| name | value |",
        "| :--- | ---: |",
        r"| a\|b | 1 |",
    ]


def test_caption_heads_both_forms_and_only_when_given():
    t = tables.table(["x"], [["1"]], caption="Table: one cell")
    assert t._repr_markdown_().splitlines()[:3] == ["Table: one cell", "", "| x |"]
    assert repr(t).splitlines() == ["Table: one cell", "x", "1"]
    plain = tables.table(["x"], [["1"]])
    assert plain._repr_markdown_().splitlines()[0] == "| x |"
    assert repr(plain).splitlines() == ["x", "1"]


def test_plain_text_pads_left_columns_on_the_right_and_right_columns_on_the_left():
    t = tables.table(["method", "error"], [["naive", "1e-8"], ["Shepperd", "2.2e-16"]],
                     align=["left", "right"])
    assert repr(t).splitlines() == [
        "method      error",
        "naive        1e-8",
        "Shepperd  2.2e-16",
    ]
    # a short last cell of a left column leaves no trailing blanks; a right column has none
    last_left = tables.table(["a", "long header"], [["1", "x"]], align=["right", "left"])
    assert repr(last_left).splitlines() == ["a  long header", "1  x"]
    numbers = tables.table(["n"], [["10"], ["2"]])
    assert repr(numbers).splitlines() == [" n", "10", " 2"]  # leading blanks are kept


@pytest.mark.parametrize("first, expected", [
    (["1", "−2"], "right"),            # a minus sign as the book prints it
    (["5%", "12%"], "right"),
    (["90°", "−45°"], "right"),
    (["1e-8", "inf"], "right"),
    (["1", "slerp"], "left"),          # one cell that is not a number
    (["x", "y"], "left"),
])
def test_the_first_column_is_right_aligned_only_when_every_cell_is_a_number(first, expected):
    t = tables.table(["key", "text", "n"], [[f, "word", "3"] for f in first])
    assert t.align == (expected, "right", "right")


def test_a_table_without_rows_aligns_its_first_column_left():
    assert tables.table(["a", "b"], []).align == ("left", "right")


@pytest.mark.parametrize("align", [["left"], ["left", "centre"], ["left", "right", "right"]])
def test_an_alignment_per_column_of_left_or_right_is_required(align):
    with pytest.raises(ValueError, match=r"^align must give 'left' or 'right' for every column$"):
        tables.table(["a", "b"], [["1", "2"]], align=align)


def test_cells_become_text_and_the_caption_is_kept():
    t = tables.table([1, 2.5], [[3, None]], caption="c")
    assert (t.header, t.rows, t.caption) == (("1", "2.5"), (("3", "None"),), "c")
