"""A parameter file's text with entries replaced or added: the one way the
benchmark scripts (study/run.py, buckling.py, tweezers.py) turn a case
file and a run's overrides into the file they run, so that a missing
subsection or entry stops them the same way."""
import re
import sys


def with_overrides(text, overrides, origin):
    """@p text with each (KEY, VALUE) of @p overrides set: KEY is
    'Subsection/Entry' (an entry missing from the subsection is added to
    it) or '/Entry' for a top-level entry (which must exist). @p origin
    names the file in the error that stops the script."""
    for key, value in overrides:
        section, entry = key.rsplit("/", 1)
        if not section:
            line = re.compile(rf"^(set {re.escape(entry)}\s*=).*$", re.M)
            if not line.search(text):
                sys.exit(f"{origin} has no top-level entry '{entry}'")
            text = line.sub(lambda m: f"{m.group(1)} {value}", text)
            continue
        block = re.search(rf"subsection {re.escape(section)}\n(.*?)\nend",
                          text, re.S)
        if block is None:
            sys.exit(f"{origin} has no subsection '{section}'")
        body = block.group(1)
        line = re.compile(rf"^(\s*set {re.escape(entry)}\s*=).*$", re.M)
        if line.search(body):
            body = line.sub(lambda m: f"{m.group(1)} {value}", body)
        else:
            body += f"\n  set {entry} = {value}"
        text = text[:block.start(1)] + body + text[block.end(1):]
    return text
