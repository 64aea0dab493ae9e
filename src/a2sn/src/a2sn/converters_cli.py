"""The ``a2sn convert-kscgr`` and ``convert-breakfast`` subcommands: real recordings -> labelled-sequences CSV."""
from . import breakfast
from .kscgr import convert_to_csv


def add_kscgr_command(sub):
    p = sub.add_parser("convert-kscgr", help="KSCGR relation intervals -> labelled-sequences CSV")
    p.add_argument("--in", dest="input", required=True, metavar="DIR")
    p.add_argument("--out", required=True, metavar="CSV")
    p.set_defaults(func=_convert_kscgr)


def add_breakfast_command(sub):
    p = sub.add_parser("convert-breakfast", help="Breakfast Actions sub-action segments -> labelled-sequences CSV "
                                                "(one camera per performance)")
    p.add_argument("--in", dest="input", required=True, metavar="DIR", help="folder holding segments.csv")
    p.add_argument("--mapping", default=breakfast.MAPPING_FILE, metavar="YAML",
                   help="sub-action -> '<object> present|moving' (default: the package's data/breakfast_mapping.yaml)")
    p.add_argument("--out", required=True, metavar="CSV")
    p.set_defaults(func=_convert_breakfast)


def _convert_kscgr(args):
    objects, sequences = convert_to_csv(args.input, args.out)
    print("%d sequences, %d objects -> %s" % (len(sequences), len(objects), args.out))
    return 0


def _convert_breakfast(args):
    objects, sequences = breakfast.convert_to_csv(args.input, args.out, args.mapping)
    print("%d performances, %d objects -> %s" % (len(sequences), len(objects), args.out))
    return 0
