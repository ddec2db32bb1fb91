"""The Python example of docs/library.md runs as written (from the source tree)."""
import pathlib
import re


def test_the_docs_python_example_runs():
    doc = pathlib.Path("docs/library.md").read_text()
    section = doc[doc.index("## Python"):]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    exec(compile(code, "docs/library.md (Python example)", "exec"), {})
