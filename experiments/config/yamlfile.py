"""Reading a YAML file for a config, strictly and within bounds, and reporting its problems.

:func:`read_yaml` is the one place a config's raw YAML is read. :func:`parse_yaml` is a
``yaml.SafeLoader`` that also refuses what a config never needs and a hostile file could use: a
key written twice in one mapping (YAML would keep the last one silently), a file larger than
:data:`MAX_YAML_BYTES`, nesting deeper than :data:`MAX_YAML_DEPTH` and more than
:data:`MAX_YAML_NODES` values once aliases are expanded (an "alias bomb"), or an alias that
contains itself. Every problem of a config is a :class:`ConfigError` line naming the file (or
``--set``), the dotted key and what is wrong; every command prints them with
:meth:`ConfigError.report` and exits with status 2. Importing this module does not import torch
or BindsNET.
"""

from __future__ import annotations

import copy
import functools
import os
import stat
import sys
from pathlib import Path
from typing import Any

import yaml

from experiments.config.schema import quote

MAX_YAML_BYTES = 1 << 20  #: [bytes] the largest YAML file read (a config is a few kB)
MAX_YAML_DEPTH = 64  #: deepest nesting of mappings and lists in a YAML document
MAX_YAML_NODES = 100_000  #: most values in a YAML document, counting each alias as what it expands to
MAX_REPORTED = 100  #: problems printed one by one; the rest are counted
MAX_LINE_CHARS = 1000  #: a problem's line is cut to this many characters


class ConfigError(Exception):
    """Every problem of a config file and its overrides: ``.problems`` = [(file, key, message)]."""

    def __init__(self, problems: list[tuple[str, str, str]]):
        self.problems = problems
        super().__init__("\n".join(self.lines()))

    def lines(self) -> list[str]:
        return [f"{src}: {key}: {msg}" if key else f"{src}: {msg}" for src, key, msg in self.problems]

    def report(self, file=None) -> int:
        """Print one ``error:`` line per problem and their count to ``file`` (stderr); return 2,
        the exit status of every command that refuses a config."""
        return report_problems(self.lines(), file)


def report_problems(lines: list[str], file=None) -> int:
    """Print ``error:`` lines and the count of problems (to stderr by default); return 2."""
    file = sys.stderr if file is None else file
    for line in lines[:MAX_REPORTED]:
        if len(line) > MAX_LINE_CHARS:
            line = line[: MAX_LINE_CHARS - 5] + " ..."
        print(f"error: {line}", file=file)
    if len(lines) > MAX_REPORTED:
        print(f"error: ... and {len(lines) - MAX_REPORTED} more", file=file)
    print(f"error: {len(lines)} problem(s); nothing was run", file=file)
    return 2


class YamlRefused(yaml.YAMLError):
    """A YAML document this package will not read (see :func:`parse_yaml`); ``problem`` says
    why and ``problem_mark`` where."""

    def __init__(self, problem: str, mark=None):
        super().__init__(problem)
        self.problem = problem
        self.problem_mark = mark


_MERGE_TAG = "tag:yaml.org,2002:merge"


class _ConfigLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` with the refusals of :func:`parse_yaml`."""

    def __init__(self, stream):
        super().__init__(stream)
        self._path: list = []  # the keys and list indices down to the node being composed

    def compose_node(self, parent, index):
        if len(self._path) >= MAX_YAML_DEPTH:
            raise YamlRefused(f"nested deeper than {MAX_YAML_DEPTH} levels", self.peek_event().start_mark)
        self._path.append(index.value if isinstance(index, yaml.ScalarNode) else index)
        try:
            return super().compose_node(parent, index)
        finally:
            self._path.pop()

    def compose_mapping_node(self, anchor):
        node = super().compose_mapping_node(anchor)
        first: dict = {}
        for key, _ in node.value:
            if not isinstance(key, yaml.ScalarNode) or key.tag == _MERGE_TAG:
                continue
            if (key.tag, key.value) in first:
                where = ".".join(str(k) for k in (*self._path, key.value) if k is not None)
                raise YamlRefused(f"duplicate key {quote(where)} (first at line {first[key.tag, key.value].line + 1}); "
                                  "a key may appear once in a mapping", key.start_mark)
            first[key.tag, key.value] = key.start_mark
        return node

    def construct_document(self, node):
        _check_expanded_size(node)
        return super().construct_document(node)

    def construct_object(self, node, deep=False):
        try:
            return super().construct_object(node, deep)
        except (ValueError, OverflowError) as err:  # a scalar Python refuses: a 5000-digit int, 2001-02-30
            raise YamlRefused(f"{quote(node.value) if isinstance(node, yaml.ScalarNode) else 'a value'} "
                              f"cannot be read ({str(err)[:200]})", node.start_mark) from None


def _check_expanded_size(root) -> None:
    """Refuse a document of more than MAX_YAML_NODES values or MAX_YAML_DEPTH levels once every
    alias is expanded, or with an alias inside what it names (YamlRefused)."""
    size: dict[int, tuple[int, int]] = {}  # id(node) -> (values, levels) of its expansion
    busy: set[int] = set()

    def walk(node, depth: int) -> tuple[int, int]:
        key = id(node)
        if key in busy:
            raise YamlRefused("an alias refers to a value that contains it", node.start_mark)
        if key not in size:
            if depth > MAX_YAML_DEPTH:
                raise YamlRefused(f"nested deeper than {MAX_YAML_DEPTH} levels once aliases are expanded",
                                  node.start_mark)
            busy.add(key)
            if isinstance(node, yaml.SequenceNode):
                children = node.value
            elif isinstance(node, yaml.MappingNode):
                children = [n for pair in node.value for n in pair]
            else:
                children = []
            count, levels = 1, 0
            for child in children:
                c, lv = walk(child, depth + 1)
                count, levels = count + c, max(levels, lv + 1)
                if count > MAX_YAML_NODES:
                    raise YamlRefused(f"holds more than {MAX_YAML_NODES} values once aliases are expanded",
                                      node.start_mark)
            busy.discard(key)
            size[key] = (count, levels)
        count, levels = size[key]
        if depth + levels > MAX_YAML_DEPTH:
            raise YamlRefused(f"nested deeper than {MAX_YAML_DEPTH} levels once aliases are expanded", node.start_mark)
        return count, levels

    walk(root, 0)


def parse_yaml(text: str) -> Any:
    """The value of one YAML document, read safely; ``yaml.YAMLError`` (:class:`YamlRefused` for
    the refusals in the module docstring) if it cannot be read.

    The value is the caller's own (a copy): a sweep reads the same task and model files once per
    run, and parsing, not copying, is what costs."""
    return copy.deepcopy(_parse(text))


@functools.lru_cache(maxsize=64)  # texts of at most MAX_YAML_BYTES
def _parse(text: str) -> Any:
    loader = _ConfigLoader(text)
    try:
        return loader.get_single_data()
    finally:
        loader.dispose()


def yaml_problem(err: yaml.YAMLError) -> str:
    """A YAML error as one message: what and where (line, column)."""
    mark = getattr(err, "problem_mark", None)
    where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
    what = getattr(err, "problem", None) or str(err)
    kind = "refused at" if isinstance(err, YamlRefused) else "YAML syntax error at"
    return f"{kind} {where}{what}" if where else f"{kind[: -len(' at')]}: {what}"


def open_regular(path: str | Path):
    """``path`` opened for reading in binary, if it is a regular file; OSError (IsADirectoryError for
    a directory) or ValueError saying why not.

    The file is opened without blocking and checked before anything is read: a FIFO with no writer,
    a terminal or a device would otherwise block the command forever, or never end."""
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0)
    fd = os.open(path, flags)
    try:
        mode = os.fstat(fd).st_mode
        if stat.S_ISDIR(mode):
            raise IsADirectoryError(21, "is a directory", str(path))
        if not stat.S_ISREG(mode):
            raise ValueError("is not a regular file (a FIFO, socket or device); give a file")
        os.set_blocking(fd, True)
        return os.fdopen(fd, "rb")
    except BaseException:
        os.close(fd)
        raise


def read_text_bounded(path: str | Path, limit: int = MAX_YAML_BYTES) -> str:
    """The text of a regular file of at most ``limit`` bytes (UTF-8); OSError or ValueError saying
    why not.

    Reads at most ``limit + 1`` bytes of a file :func:`open_regular` opened, so a huge file ends at
    once and a FIFO or a device is refused before it is read."""
    with open_regular(path) as f:
        data = f.read(limit + 1)
    if len(data) > limit:
        raise ValueError(f"is larger than {limit} bytes; a config is a few kB")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        raise ValueError(f"is not UTF-8 text ({err.reason} at byte {err.start})") from None


def read_yaml(path: str | Path) -> dict:
    """The mapping in a YAML file, or :class:`ConfigError` naming the file (and the line)."""
    path = Path(path)
    src = str(path)
    try:
        text = read_text_bounded(path)
    except FileNotFoundError:
        raise ConfigError([(src, "", "file not found")]) from None
    except IsADirectoryError:
        raise ConfigError([(src, "", "cannot be read: is a directory; give a config file")]) from None
    except OSError as err:
        raise ConfigError([(src, "", f"cannot be read: {err.strerror or err}")]) from None
    except ValueError as err:
        raise ConfigError([(src, "", f"cannot be read: {err}")]) from None
    try:
        data = parse_yaml(text)
    except yaml.YAMLError as err:
        raise ConfigError([(src, "", yaml_problem(err))]) from None
    if data is None:
        raise ConfigError([(src, "", "is empty; a config is a mapping of keys (see configs/ff_pd.yaml)")])
    if not isinstance(data, dict):
        raise ConfigError([(src, "", f"must be a mapping of keys, got a {type(data).__name__}")])
    return data


