"""Copy a finished run's tables into a committed archive folder (the chapter 4 resolution study
and the chapter 6 runs): the report of a fresh clone keeps the runs that took hours."""
import gzip
import os
import shutil

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The run's own record of where its scene came from (scene.ini's header, run.json's scene_file):
# kept relative to the repository, so that the archive names no folder of the machine that ran it.
RELATIVE_PATHS = (".ini", ".json")


def archive_run(path, target, names, gzipped=("series.csv",)):
    """Copy names (files of the run folder `path`) into `target`, the `gzipped` ones as NAME.gz
    with reproducible bytes; a name missing in the run is dropped from the archive as well."""
    os.makedirs(target, exist_ok=True)
    for name in names:
        source = os.path.join(path, name)
        for old in (os.path.join(target, name), os.path.join(target, name + ".gz")):
            if os.path.exists(old):
                os.remove(old)
        if not os.path.isfile(source):
            continue
        if name in gzipped:
            with open(source, "rb") as f, gzip.GzipFile(os.path.join(target, name + ".gz"), "wb", mtime=0) as g:
                shutil.copyfileobj(f, g)
        elif name.endswith(RELATIVE_PATHS):
            with open(source) as f:
                text = f.read()
            with open(os.path.join(target, name), "w") as f:
                f.write(text.replace(ROOT + os.sep, ""))
        else:
            shutil.copy2(source, os.path.join(target, name))
