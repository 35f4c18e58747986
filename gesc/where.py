"""Where a study's results go (gesc.config.results_dir), for the Makefile:

    python -m gesc.where [--scale S] [CONFIGFILE ...]

prints results/<scale> (the default variant) or results/<variant>/<scale>, for config.yaml with
the CONFIGFILEs laid over it in order (as Snakemake's --configfile lays them).
"""
import argparse

from gesc.config import deep_merge, load_config, read_yaml, results_dir


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m gesc.where", description=__doc__.split("\n")[0])
    ap.add_argument("--scale", default=None, help="the scale (default: the config's)")
    ap.add_argument("configfiles", nargs="*", help="config files laid over config.yaml")
    a = ap.parse_args(argv)
    over = {}
    for path in a.configfiles:
        over = deep_merge(over, read_yaml(path))
    print(results_dir(load_config(scale=a.scale, overrides=over)))


if __name__ == "__main__":
    main()
