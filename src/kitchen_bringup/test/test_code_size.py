"""The workspace's size rules: no function in src/ over 80 lines, no source file over 600 lines.

Python functions are measured with ast (from ``def`` to their last line); C++ functions by a
scan that matches braces in the code with comments, strings and character literals blanked,
from the line of the body's opening brace to its closing one. A brace opens a function body
when the code before it ends like a function head (a closing parenthesis, maybe followed by
qualifiers, a trailing return type or a member initializer list) and it is not already inside
a function: a lambda or a block counts towards the function around it.
"""
import ast
import os
import re

import pytest

SRC = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
MAX_FUNCTION_LINES = 80
MAX_FILE_LINES = 600
CXX_SUFFIXES = ('.cpp', '.cc', '.h', '.hpp')

CONTROL = re.compile(r'^(if|for|while|switch|catch|else|do|return)\b')
FUNCTION_HEAD = re.compile(r'\)\s*(const|override|final|noexcept|mutable|\s)*(->[^{;]*)?$')
INITIALIZER_LIST = re.compile(r'\)\s*(noexcept\s*)?:\s*[\w:]+\s*[({]')


def blank_non_code(text):
    """The C++ text with comments, strings and character literals emptied, newlines kept."""
    keep_lines = lambda match: '\n' * match.group(0).count('\n')
    text = re.sub(r'/\*.*?\*/', keep_lines, text, flags=re.S)
    text = re.sub(r'//[^\n]*', '', text)
    text = re.sub(r'"([^"\\\n]|\\.)*"', '""', text)
    return re.sub(r"'([^'\\\n]|\\.)*'", "''", text)


def brace_kind(head, in_function):
    """'body' when the brace after head opens a function body, 'member' when it brace-initialises
    a member in a constructor's initializer list, 'block' otherwise (classes, namespaces, blocks)."""
    head = ' '.join(head.split())
    if in_function or head.startswith('#') or CONTROL.match(head):
        return 'block'
    if INITIALIZER_LIST.search(head):
        return 'member' if re.search(r'\w$', head) else 'body'
    return 'body' if FUNCTION_HEAD.search(head) else 'block'


def function_name(head):
    """The qualified name in a function head: `Recogniser::load` of `Recogniser Recogniser::load(...)`."""
    name = re.search(r'(~?[A-Za-z_][\w:~]*)\s*\(', head)
    return name.group(1) if name else ' '.join(head.split())[-60:]


def cxx_functions(text):
    """[(first line, number of lines, name)] of the function bodies in C++ source text."""
    code = blank_non_code(text)
    found, stack = [], []        # stack: (kind, line of the brace, where its head started)
    line, head_start = 1, 0
    for i, char in enumerate(code):
        if char == '\n':
            line += 1
        elif char == '{':
            in_function = any(kind == 'body' for kind, _, _ in stack)
            stack.append((brace_kind(code[head_start:i], in_function), line, head_start))
            head_start = i + 1
        elif char == '}' and stack:
            kind, start, head_of_brace = stack.pop()
            if kind == 'body':
                name = function_name(code[head_of_brace:code.index('{', head_of_brace)])
                found.append((start, line - start + 1, name))
            # After a member's braces the constructor's head goes on to its body.
            head_start = head_of_brace if kind == 'member' else i + 1
        elif char in ';}':
            head_start = i + 1
    return found


def python_functions(text, path):
    """[(first line, number of lines, name)] of every function and method in Python source text."""
    tree = ast.parse(text, filename=path)
    return [(node.lineno, node.end_lineno - node.lineno + 1, node.name) for node in ast.walk(tree)
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))]


def is_python(path):
    if path.endswith(('.py', '.cfg')):
        return True
    if os.path.splitext(path)[1] or not os.access(path, os.X_OK):
        return False
    with open(path, 'rb') as f:
        return b'python' in f.readline()


def source_files():
    """(path, language) of every C++ and Python source under src/."""
    for folder, dirs, files in os.walk(SRC):
        dirs[:] = sorted(d for d in dirs if not d.startswith('.'))
        for name in sorted(files):
            path = os.path.join(folder, name)
            if name.endswith(CXX_SUFFIXES):
                yield path, 'c++'
            elif is_python(path):
                yield path, 'python'


def long_functions():
    found = []
    for path, language in source_files():
        with open(path, encoding='utf-8') as f:
            text = f.read()
        functions = cxx_functions(text) if language == 'c++' else python_functions(text, path)
        found += ['%s:%d %s (%d lines)' % (os.path.relpath(path, SRC), start, name, length)
                  for start, length, name in functions if length > MAX_FUNCTION_LINES]
    return found


def long_files():
    found = []
    for path, _ in source_files():
        with open(path, encoding='utf-8') as f:
            count = sum(1 for _ in f)
        if count > MAX_FILE_LINES:
            found.append('%s (%d lines)' % (os.path.relpath(path, SRC), count))
    return found


def test_no_function_in_src_is_over_80_lines():
    found = long_functions()
    assert not found, '%d functions over %d lines:\n  %s' % (len(found), MAX_FUNCTION_LINES, '\n  '.join(found))


def test_no_source_file_in_src_is_over_600_lines():
    found = long_files()
    assert not found, '%d files over %d lines:\n  %s' % (len(found), MAX_FILE_LINES, '\n  '.join(found))


# The scanner itself, on small pieces of C++.

def lengths(code):
    return [(start, length) for start, length, _ in cxx_functions(code)]


def test_scanner_measures_a_function_from_brace_to_brace():
    assert lengths('int f(int a)\n{\n  return a;\n}\n') == [(2, 3)]
    assert cxx_functions('Recogniser Recogniser::load(const std::string& dir) {\n}\n')[0][2] == 'Recogniser::load'


SCANNER_CASES = {
    'blocks and lambdas count in the function around them':
        ('void f() {\n  if (x) {\n    y();\n  }\n  auto g = [](int a) {\n    return a;\n  };\n'
         '  for (;;) { break; }\n}\n', [(1, 9)]),
    'braces in comments, strings and characters are not code':
        ('void f() {  // }\n  /* { */ s = "}{";\n  c = \'{\';\n}\n', [(1, 4)]),
    'methods in classes and namespaces, not the classes':
        ('namespace n {\nclass A : public B {\n public:\n  int get() const override {\n    return 1;\n  }\n'
         '  enum class E { a, b };\n};\n}  // namespace n\n', [(4, 3)]),
    'a constructor with brace-initialised members':
        ('A::A(int a)\n    : a_(a), b_{a, 2}, c_{} {\n  run();\n  more();\n}\n', [(2, 4)]),
    'test macros and trailing return types':
        ('TEST(Suite, Case) {\n  EXPECT_TRUE(x);\n}\nauto f() -> int {\n  return 1;\n}\n', [(1, 3), (4, 3)]),
}


@pytest.mark.parametrize('case', sorted(SCANNER_CASES))
def test_scanner_cases(case):
    code, expected = SCANNER_CASES[case]
    assert lengths(code) == expected


def test_python_functions_include_methods_and_nested_functions():
    code = 'class A:\n    def m(self):\n        def inner():\n            pass\n        return 1\n'
    assert sorted(python_functions(code, 'a.py')) == [(2, 4, 'm'), (3, 2, 'inner')]


@pytest.mark.parametrize('name, expected', [('tool.py', True), ('Stage.cfg', True), ('notes.txt', False)])
def test_python_files_are_known_by_suffix(tmp_path, name, expected):
    path = tmp_path / name
    path.write_text('#!/usr/bin/env python3\n')
    assert is_python(str(path)) == expected
