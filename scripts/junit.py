#!/usr/bin/python3
"""JUnit XML helpers for scripts/test.

  junit.py record NAME EXIT_CODE LOG OUT.xml   one test case from a command's exit code and log
  junit.py summary DIR                        count every test case under DIR (gtest, pytest, lint
                                              files, the cases of rostest nodes' rosunit-* reports and
                                              a rostest-* run that failed), print
                                              the reliability cases among them and
                                              'tests: N passed, N failed, N skipped', exit 1 on failures
"""
import pathlib
import re
import sys
import xml.etree.ElementTree as ET

# ANSI colour codes and other control characters are not allowed in XML text.
NOT_XML = re.compile(r'\x1b\[[0-9;]*[A-Za-z]|[\x00-\x08\x0b\x0c\x0e-\x1f]')

# Reliability cases (bad inputs, faults, malformed files) are found by name: a test case whose
# gtest suite, pytest file, rostest test-name or own name holds one of these words counts in
# that category.
RELIABILITY = (('bad inputs', (('bad', 'input'), ('fuzz',))), ('faults', (('fault',),)),
               ('malformed files', (('malformed',), ('bad', 'file'))))
WORD = re.compile(r'[A-Z]?[a-z0-9]+|[A-Z]+(?![a-z])')


def holds_words(text, phrase):
    """Whether ``phrase`` (lower-case words) occurs in ``text`` (snake_case or CamelCase names),
    each word at least as a word's beginning: ('fault',) is in 'FaultsTried', not in 'defaults'."""
    words = [w.lower() for w in WORD.findall(text)]
    return any(all(words[i + k].startswith(p) for k, p in enumerate(phrase))
               for i in range(len(words) - len(phrase) + 1))


def record(name, exit_code, log_path, out_path):
    log = NOT_XML.sub('', pathlib.Path(log_path).read_text(errors='replace'))
    suite = ET.Element('testsuite', name=name, tests='1', failures='0' if exit_code == 0 else '1')
    case = ET.SubElement(suite, 'testcase', classname='lint', name=name)
    if exit_code != 0:
        ET.SubElement(case, 'failure', message=f'{name} exited {exit_code}').text = log
    out = pathlib.Path(out_path)
    out.parent.mkdir(parents=True, exist_ok=True)
    ET.ElementTree(suite).write(out, encoding='utf-8', xml_declaration=True)


def reliability_counts(results_dir):
    """{category: number of test cases} over the result files. A rostest counts by the cases of its
    node's own report (rosunit-*), which has one case per bad input or fault tried."""
    counts = {category: 0 for category, _ in RELIABILITY}
    for path in pathlib.Path(results_dir).rglob('*.xml'):
        if path.name.startswith('rostest-'):
            continue
        try:
            cases = list(ET.parse(path).getroot().iter('testcase'))
        except ET.ParseError:
            continue  # counted as a failure by summary()
        for case in cases:
            text = f"{path.stem} {case.get('classname', '')} {case.get('name', '')}"
            for category, phrases in RELIABILITY:
                if any(holds_words(text, phrase) for phrase in phrases):
                    counts[category] += 1
                    break
    return counts


def summary(results_dir):
    passed, failed, skipped, failures = 0, 0, 0, []
    for path in sorted(pathlib.Path(results_dir).rglob('*.xml')):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as error:
            failed += 1
            failures.append(f'{path}: unreadable result file ({error})')
            continue
        for case in root.iter('testcase'):
            # rostest-*.xml holds one case that passes whenever the test node wrote its report
            # (rosunit-*.xml, one case per test, counted there); it fails only when the node did
            # not (crashed, timed out), and only then is it counted.
            if path.name.startswith('rostest-') and case.find('failure') is None and case.find('error') is None:
                continue
            label = f"{case.get('classname', '')}.{case.get('name', '')} ({path.name})"
            if case.find('failure') is not None or case.find('error') is not None:
                failed += 1
                failures.append(label)
            elif case.find('skipped') is not None or case.get('status') == 'notrun':
                skipped += 1
            else:
                passed += 1
    for label in failures:
        print(f'FAILED {label}')
    if passed + failed == 0:
        print('tests: no test case ran')
        return 1
    counts = reliability_counts(results_dir)
    print('reliability: ' + ', '.join(f'{n} {category}' for category, n in counts.items()) + ' tried')
    print(f'tests: {passed} passed, {failed} failed, {skipped} skipped')
    return 1 if failed else 0


if __name__ == '__main__':
    if len(sys.argv) == 6 and sys.argv[1] == 'record':
        record(sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5])
    elif len(sys.argv) == 3 and sys.argv[1] == 'summary':
        sys.exit(summary(sys.argv[2]))
    else:
        sys.exit(__doc__)
