#!/usr/bin/env python3
"""docs/experiment.md documents every key the experiment loaders accept.

The keys are collected from the code itself: every string in an
`allowOnly({...})` or `allowOnly(withCommonKeys({...}))` list under
optimize/ (experiment, variables, objectives, optimizers, sweeps, model
changes), every objective type registered with registerCostTerm /
registerMeasureTerm and every optimizer type of optimizer_registry.cpp. Each
must appear in docs/experiment.md as `key` (in backquotes). A key added to a
loader without its line in the reference fails this test.
Usage: experiment_doc_test.py SOURCE_DIR
"""
import glob
import os
import re
import sys
import unittest

SOURCE = sys.argv[1] if len(sys.argv) > 1 else os.getcwd()


def loader_keys():
    keys = {}
    files = glob.glob(os.path.join(SOURCE, "optimize", "**", "*.cpp"), recursive=True)
    for path in sorted(files):
        with open(path) as f:
            text = f.read()
        for m in re.finditer(r"allowOnly\(\s*(?:withCommonKeys\(\s*)?\{([^}]*)\}", text):
            for k in re.findall(r'"([^"]+)"', m.group(1)):
                keys.setdefault(k, os.path.relpath(path, SOURCE))
        for m in re.finditer(r'register(?:CostTerm|MeasureTerm)\(\s*"([^"]+)"', text):
            keys.setdefault(m.group(1), os.path.relpath(path, SOURCE))
        if path.endswith("optimizer_registry.cpp"):
            for k in re.findall(r'm\["([^"]+)"\]', text):
                keys.setdefault(k, os.path.relpath(path, SOURCE))
    return keys


class ExperimentDoc(unittest.TestCase):
    def test_every_loader_key_is_documented(self):
        keys = loader_keys()
        self.assertGreater(len(keys), 80)  # the collection itself works
        for k in ("sigma0", "bounds", "angle_tolerance_deg", "MinAct", "cmaes", "scale", "transform"):
            self.assertIn(k, keys)
        with open(os.path.join(SOURCE, "docs", "experiment.md")) as f:
            doc = f.read()
        missing = sorted("%s (%s)" % (k, where) for k, where in keys.items() if "`%s`" % k not in doc
                         and "`%s:" % k not in doc and "`%s: " % k not in doc)
        self.assertEqual(missing, [], "keys the loaders accept but docs/experiment.md does not document")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
