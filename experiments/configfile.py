"""Reading a config: YAML file, ``--set`` overrides, every problem at once, the resolved dump.

``load_config(path, overrides)`` is the one place raw YAML is read. Every problem in the file and
in the ``--set`` overrides is collected and raised at once as :class:`ConfigError`, each naming
the file, the dotted key, what is wrong and what is allowed; every command that refuses a config
prints them with :meth:`ConfigError.report` and exits with status 2. Importing this module does
not import torch or BindsNET.

YAML is read by :func:`parse_yaml`, a ``yaml.SafeLoader`` that also refuses what a config never
needs and a hostile file could use: a key written twice in one mapping (YAML would keep the last
one silently), a file larger than :data:`MAX_YAML_BYTES`, nesting deeper than
:data:`MAX_YAML_DEPTH` and more than :data:`MAX_YAML_NODES` values once aliases are expanded (an
"alias bomb"), or an alias that contains itself.

A config file may be built on another (:func:`read_config_data`): ``base:`` names that config,
relative to this file, and ``set:`` holds dotted keys over it, as ``--set`` lines would, before
the command line's own. Such a file has no other keys, and its ``name`` is its file's stem unless
``set:`` gives one. A base may itself have a base; a loop is an error.
"""

from __future__ import annotations

import copy
import os
import sys
from pathlib import Path
from typing import Any

import yaml

from .config import Config
from .memory import memory_problems
from .phase import merge_phase_worlds
from .schema import MISSING, SchemaProblems, build, field_hint, quote, to_plain, unknown_key
from .trained_span import with_trained_clip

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
    the refusals in the module docstring) if it cannot be read."""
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


def read_text_bounded(path: str | Path, limit: int = MAX_YAML_BYTES) -> str:
    """The text of a file of at most ``limit`` bytes (UTF-8); OSError or ValueError saying why not.

    Reads at most ``limit + 1`` bytes, so a device or a huge file ends at once."""
    with open(path, "rb") as f:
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


def is_dotted_key(key: Any) -> bool:
    """Whether ``key`` is written as a dotted config key (``pd.kp``, ``phases.1.trials``): a
    string of non-empty parts. Whether the schema has it is checked apart."""
    return isinstance(key, str) and bool(key) and all(key.split("."))


def is_sweep_data(data: Any) -> bool:
    """Whether a file's mapping is a sweep file rather than a config (a config has no grid or seeds)."""
    return isinstance(data, dict) and ("grid" in data or "seeds" in data)


def parse_override(text: str) -> tuple[str, Any]:
    """``dotted.key=value`` -> (key, YAML-parsed value); ValueError says what is wrong."""
    if len(text) > MAX_LINE_CHARS:
        raise ValueError(f"--set {quote(text)}: longer than {MAX_LINE_CHARS} characters")
    key, sep, raw = text.partition("=")
    key = key.strip()
    if not sep or not is_dotted_key(key):
        raise ValueError(f"--set {text!r}: expected dotted.key=value, e.g. --set pd.kp=2e5")
    try:
        value = parse_yaml(raw) if raw.strip() else None
    except yaml.YAMLError as err:
        raise ValueError(f"--set {text!r}: the value is not valid YAML ({yaml_problem(err)})") from None
    return key, value


def apply_override(data: dict, key: str, value: Any) -> None:
    """Set ``data[key]`` for a dotted key, creating mappings as needed; list items by index."""
    try:
        _set_key(data, key, value)
    except ValueError as err:
        raise ValueError(f"--set {key}: {err}") from None


def _set_key(data: dict, key: str, value: Any) -> None:
    """:func:`apply_override`; the ValueError names no source."""
    if field_hint(Config, key) is MISSING:
        raise ValueError(unknown_key(Config, key))
    node: Any = data
    parts = key.split(".")
    for i, part in enumerate(parts):
        last = i == len(parts) - 1
        if isinstance(node, list):
            idx = int(part) if part.isdigit() else -1
            if not 0 <= idx < len(node):
                raise ValueError(f"index {part} is out of range (the list has {len(node)} items)")
            if last:
                node[idx] = value
            else:
                node = node[idx]
        elif isinstance(node, dict):
            if last:
                node[part] = value
            else:
                if node.get(part) is None:
                    if part == "phases":  # a list in the schema: start from the defaults
                        node[part] = to_plain(Config().phases)
                    else:
                        node[part] = {}
                node = node[part]
        else:
            raise ValueError(f"{'.'.join(parts[:i])} is not a mapping or list")


def load_config(path: str | Path, overrides: list[str] | tuple[str, ...] = ()) -> Config:
    """Read, override and validate a config; :class:`ConfigError` lists every problem."""
    return config_from_dict(read_config_data(path), str(path), overrides)


#: the keys of a config file built on another one (:func:`read_config_data`)
DERIVED_KEYS = ("base", "set")


def read_config_data(path: str | Path, _chain: tuple[Path, ...] = ()) -> dict:
    """The mapping of a config file, with its ``base:`` resolved: the base config's mapping (its
    own base resolved first) with this file's ``set:`` applied, key by key as ``--set`` would,
    and ``name`` the file's stem unless ``set:`` gives one. A file without ``base:`` is returned as
    read. :class:`ConfigError` names the file and the key: a key beside ``base:`` and ``set:``,
    a base that cannot be read, is a sweep file, is not a valid config by itself or names a file
    of the chain again, a ``set:`` key the schema does not have.

    ``_chain`` holds the files that named this one as their base."""
    return resolve_config_data(read_yaml(path), path, _chain)


def resolve_config_data(data: dict, path: str | Path, _chain: tuple[Path, ...] = ()) -> dict:
    """:func:`read_config_data` on the mapping ``data`` already read from the file ``path``."""
    path = Path(path)
    src = str(path)
    if is_sweep_data(data):
        raise ConfigError([(src, "", "is a sweep file (it has grid: or seeds:); "
                                     + ("a config's base must be a config" if _chain
                                        else "run it with python -m experiments.sweep"))])
    if "base" not in data:
        return data
    chain = _chain + (Path(os.path.abspath(path)),)
    problems = [(src, str(key), f"a config with base: holds only {' and '.join(DERIVED_KEYS)}: (write the "
                                f"change as a dotted key under set:, e.g. set: {{{key}.KEY: VALUE}})")
                for key in data if key not in DERIVED_KEYS]
    set_block = data.get("set")
    if set_block is None:
        set_block = {}
    elif not isinstance(set_block, dict):
        problems.append((src, "set", f"must be a mapping of dotted key: value, got a {type(set_block).__name__}"))
        set_block = {}
    base = data["base"]
    if not isinstance(base, str) or not base.strip():
        problems.append((src, "base", f"must be the path of the base config, relative to this file, got {quote(base)}"))
        raise ConfigError(problems)
    base_path = Path(os.path.normpath(path.parent / base))
    if Path(os.path.abspath(base_path)) in chain:
        shown = " -> ".join(str(p) for p in chain + (Path(os.path.abspath(base_path)),))
        raise ConfigError(problems + [(src, "base", f"configs name each other as base in a loop: {shown}")])
    try:
        base_data = read_config_data(base_path, chain)
        config_from_dict(base_data, str(base_path))
    except ConfigError as err:  # the base's own problems, each naming its file and key
        problems.extend((src, "base", line) for line in err.lines())
        raise ConfigError(problems) from None
    if "name" not in set_block:
        base_data["name"] = path.stem
    for key, value in set_block.items():
        if not is_dotted_key(key):
            problems.append((src, f"set.{key}", f"must be a dotted config key such as pd.kp, got {quote(key)}"))
            continue
        try:
            _set_key(base_data, key, value)
        except ValueError as err:
            problems.append((src, f"set.{key}", str(err)))
    if problems:
        raise ConfigError(problems)
    return base_data


def config_from_dict(data: dict, src: str, overrides: list[str] | tuple[str, ...] = ()) -> Config:
    """Validate an already-parsed config mapping (``src`` names it in messages)."""
    data = copy.deepcopy(data)
    problems: list[tuple[str, str, str]] = []
    for text in overrides:
        try:
            key, value = parse_override(text)
            apply_override(data, key, value)
        except ValueError as err:
            problems.append(("--set", "", str(err)))
    problems.extend((src, key, msg) for key, msg in merge_phase_worlds(data))
    # the file's own problems are reported beside the bad overrides (those are left out)
    try:
        cfg = build(Config, data)
    except SchemaProblems as err:
        problems.extend((src, key, msg) for key, msg in err.problems)
    else:  # what a run of this config would take, once it is known to be buildable
        cfg, clip_problems = with_trained_clip(cfg)
        problems.extend((src, key, msg) for key, msg in clip_problems)
        problems.extend((src, key, msg) for key, msg in memory_problems(cfg))
    if problems:
        raise ConfigError(problems)
    return cfg


def dump_config(cfg: Config, extra: dict | None = None) -> str:
    """The resolved config as YAML, every default filled in, ``extra`` keys first."""
    plain = dict(extra or {})
    plain.update(to_plain(cfg))
    return yaml.safe_dump(plain, sort_keys=False)


def config_header(source: str, commit: str, overrides: tuple[str, ...] | list[str] = (), note: str = "") -> str:
    """The comment lines on top of a run's ``config.yaml``: where it came from, the commit, the
    ``--set`` lines (so ``python -m experiments.run SOURCE --set ...`` gives the same config)."""
    head = f"# resolved config of {source}{note}\n# git_commit: {commit}\n"
    return head + "".join(f"# --set {o}\n" for o in overrides)
