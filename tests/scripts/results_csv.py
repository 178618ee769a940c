"""Helpers of the Python script tests: load a repository script as a module or run it,
and the header of solve's results.csv."""
import importlib.util
import os
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")

HEADER = "id,map,agents,solver,solved,soc,soc_lb,makespan,sum_of_loss,first_ms,first_sum_of_loss,final_ms,time_limit_s\n"


def script_path(relpath):
    return os.path.join(ROOT, relpath)


def load(name, relpath):
    """The script ROOT/relpath as module `name`."""
    spec = importlib.util.spec_from_file_location(name, script_path(relpath))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def run_script(relpath, args):
    """Runs ROOT/relpath with `args`; the CompletedProcess, stdout and stderr captured."""
    return subprocess.run([sys.executable, script_path(relpath)] + list(args), capture_output=True,
                          text=True)
