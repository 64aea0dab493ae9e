"""Strict reading of the package's YAML files: a key given twice, a key the format does not
have or a value that is not a finite number is refused with the file and the key named."""
import math

import yaml

from .errors import A2SNError


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader that refuses a key given twice in one mapping (PyYAML keeps the last one,
    so a duplicated key would silently override the first)."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            if isinstance(key, (str, int, float, bool)) and key in seen:
                raise yaml.constructor.ConstructorError(None, None, "duplicate key %r" % (key,), key_node.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep)


def load_yaml(path):
    """Parse a YAML file; unreadable, non-UTF-8 or invalid files, and duplicate keys, raise A2SNError."""
    try:
        with open(path, encoding="utf-8") as f:
            return yaml.load(f, Loader=_StrictLoader)
    except OSError as e:
        raise A2SNError("%s: cannot read: %s" % (path, e.strerror)) from None
    except UnicodeDecodeError as e:
        raise A2SNError("%s: not UTF-8 text (byte %d)" % (path, e.start)) from None
    except RecursionError:
        raise A2SNError("%s: invalid YAML: nested too deeply" % path) from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = " line %d" % (mark.line + 1) if mark else ""
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]  # a ReaderError's str() has several lines
        raise A2SNError("%s:%s invalid YAML: %s" % (path, where, problem)) from None


def reject_unknown_keys(mapping, known, where):
    """A2SNError naming the first key of ``mapping`` not in ``known``: a misspelt key must not
    be silently ignored."""
    unknown = [k for k in mapping if k not in known]
    if unknown:
        raise A2SNError("%s: unknown key %r (known: %s)" % (where, unknown[0], ", ".join(known)))


def is_number(x):
    """A finite int or float from a parsed file (not a bool, not a numeric string)."""
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)
