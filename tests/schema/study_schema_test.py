#!/usr/bin/python3
"""docs/study.schema.json against the checker's truth, in CI (python3-jsonschema).

Every study.json of the repository (the shipped studies and every test
study, all of which `clicker check` accepts) must validate, and the mistakes
`clicker check` reports as unknown keys (issue 14's typos among them) must
not. A key the checker learns and the schema lacks fails the first half as
soon as a study uses it; a key the schema allows and the checker does not
fails the second half for the cases below.

Usage: study_schema_test.py SOURCE_DIR
"""
import copy
import glob
import json
import os
import sys

import jsonschema

root = sys.argv[1]
schema = json.load(open(os.path.join(root, "docs", "study.schema.json")))
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
failures = []

studies = sorted(glob.glob(os.path.join(root, "studies", "*", "study.json")) +
                 glob.glob(os.path.join(root, "tests", "**", "study.json"), recursive=True))
studies = [s for s in studies if "node_modules" not in s]
if len(studies) < 15:
    failures.append(f"only {len(studies)} study files found")
for path in studies:
    for error in validator.iter_errors(json.load(open(path))):
        failures.append(f"{os.path.relpath(path, root)}: /{'/'.join(map(str, error.absolute_path))}: {error.message[:160]}")

default = json.load(open(os.path.join(root, "tests", "fixtures", "one-block-study", "study.json")))


def mutated(change):
    doc = copy.deepcopy(default)
    change(doc)
    return doc


def rename(obj, old, new):
    obj[new] = obj.pop(old)


rejected = {
    "titel": lambda d: rename(d, "title", "titel"),
    "recruitment.prolifc": lambda d: d["recruitment"].update(prolifc=True),
    "design.asignment": lambda d: d["design"].update(asignment="balanced"),
    "a consent's agree_lable": lambda d: d["phases"][0].update(agree_lable="Yes"),
    "a survey item's requried": lambda d: d["phases"][1]["items"][0].update(requried=True),
    "a survey's field on the consent": lambda d: d["phases"][0].update(items=[]),
    "a block's sped": lambda d: d["phases"][2]["block"].update(sped={}),
    "a learner's polcy": lambda d: d["phases"][2]["block"]["learner"].update(polcy="exact"),
    "an outcome's cdoe": lambda d: d["outcomes"]["completed"].update(cdoe="X"),
    "an unknown phase type": lambda d: d["phases"][1].update(type="quiz"),
    "a strings key": lambda d: d["strings"].update(contine="Continue"),
}
for name, change in rejected.items():
    if validator.is_valid(mutated(change)):
        failures.append(f"the schema accepts {name}, which clicker check rejects")
allowed = {
    "$schema": lambda d: d.update({"$schema": "../../docs/study.schema.json"}),
    "$comment in a phase": lambda d: d["phases"][1].update({"$comment": "a note"}),
    "no estimated_minutes (a draft)": lambda d: d.pop("estimated_minutes"),
}
for name, change in allowed.items():
    for error in validator.iter_errors(mutated(change)):
        failures.append(f"the schema refuses {name}: {error.message[:160]}")

for f in failures:
    print("FAIL:", f)
print(f"{len(studies)} study files, {len(rejected)} refused mistakes, {len(allowed)} allowed forms: "
      + ("ok" if not failures else f"{len(failures)} failures"))
sys.exit(1 if failures else 0)
