"""Where a study's results go (gesc.config.results_dir), for the Makefile:

    python -m gesc.where [--scale S] [CONFIGFILE ...]
    python -m gesc.where --sets CONFIGFILE ...

prints results/<scale> (the default variant) or results/<variant>/<scale>, for config.yaml with
the CONFIGFILEs laid over it in order (as Snakemake's --configfile lays them); with ``--sets``,
the model settings of the CONFIGFILEs as the YADE scripts' ``--set KEY=VALUE`` arguments (for a
job run outside the workflow, e.g. the paper's resolution of a variant).
"""
import argparse
import json
import shlex

from gesc.config import deep_merge, load_config, read_yaml, results_dir


# what a variant names that no YADE script reads: the workflow's own keys
WORKFLOW_KEYS = ("model_variant", "dem.rate_band")


def model_settings(over, prefix=""):
    """The leaves of a config overlay as ``KEY=VALUE`` (dotted key, compact JSON value), the
    workflow's keys left out."""
    out = []
    for key, value in sorted(over.items()):
        dotted = prefix + key
        if isinstance(value, dict):
            out += model_settings(value, dotted + ".")
        elif dotted not in WORKFLOW_KEYS:
            # JSON is YAML: the value reads back with its type (a string stays a string)
            out.append("%s=%s" % (dotted, json.dumps(value, separators=(",", ":"))))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m gesc.where", description=__doc__.split("\n")[0])
    ap.add_argument("--scale", default=None, help="the scale (default: the config's)")
    ap.add_argument("--sets", action="store_true", help="print the overlay's settings as --set arguments")
    ap.add_argument("configfiles", nargs="*", help="config files laid over config.yaml")
    a = ap.parse_args(argv)
    over = {}
    for path in a.configfiles:
        over = deep_merge(over, read_yaml(path))
    if a.sets:
        print(" ".join("--set %s" % shlex.quote(s) for s in model_settings(over)))
        return
    print(results_dir(load_config(scale=a.scale, overrides=over)))


if __name__ == "__main__":
    main()
