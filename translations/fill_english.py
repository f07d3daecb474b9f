#!/usr/bin/env python3
"""Marks every unfinished message of footnav_en.ts finished, translation = source.

English is the source language, so its .ts only needs the plural forms of the
%n messages: "(s)" in the source becomes "" (one) and "s" (other); write a
better pair by hand where that reads wrong. Lists the unfinished messages of
the other .ts files so the translator knows what is left.
Run after `cmake --build <build> --target update_translations`, then run that
target again so lupdate writes the files back in its own layout
(docs/translations.md).
"""
import pathlib
import sys
import xml.etree.ElementTree as ET

HERE = pathlib.Path(__file__).resolve().parent


def unfinished(path):
    tree = ET.parse(path)
    for ctx in tree.getroot().iter('context'):
        for m in ctx.iter('message'):
            tr = m.find('translation')
            if tr.get('type') == 'unfinished':
                yield tree, ctx.find('name').text, m, tr


def fill_english(path):
    tree, count = ET.parse(path), 0
    for ctx in tree.getroot().iter('context'):
        for m in ctx.iter('message'):
            tr = m.find('translation')
            if tr.get('type') != 'unfinished':
                continue
            src = m.find('source').text or ''
            del tr.attrib['type']
            if m.get('numerus') == 'yes':
                for c in list(tr):
                    tr.remove(c)
                for form in (src.replace('(s)', ''), src.replace('(s)', 's')):
                    ET.SubElement(tr, 'numerusform').text = form
            else:
                tr.text = src
            count += 1
    body = ET.tostring(tree.getroot(), encoding='unicode')
    path.write_text('<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n' + body + '\n',
                    encoding='utf-8')
    return count


def main():
    print(f'footnav_en.ts: {fill_english(HERE / "footnav_en.ts")} message(s) filled')
    left = 0
    for ts in sorted(HERE.glob('footnav_*.ts')):
        if ts.name == 'footnav_en.ts':
            continue
        for _, context, m, _ in unfinished(ts):
            print(f'{ts.name}: [{context}] {m.find("source").text!r} is untranslated')
            left += 1
    return 1 if left else 0


if __name__ == '__main__':
    sys.exit(main())
