#!/usr/bin/env python3
"""Create the Unity .meta file of every file and folder Unity imports from this package.

Unity needs one `<name>.meta` beside each asset, holding a GUID that must never change once committed (scenes,
prefabs and asmdef references point at it), so existing .meta files are never rewritten. What Unity imports:
everything under the package root except hidden names (starting with '.'), names ending in '~' (Unity skips
them; the contents of Samples~ are the exception because the Package Manager copies a sample into the user's
Assets), build outputs (bin/, obj/) and whatever git ignores (data/, a host project's Library/, ...).

Usage (from anywhere):
    python3 Tools~/generate_metas.py            create the missing .meta files, print them
    python3 Tools~/generate_metas.py --check    change nothing; exit 1 if a .meta is missing or orphaned
    python3 Tools~/generate_metas.py --tracked-only   consider only files git already tracks
    python3 Tools~/generate_metas.py --prune    also delete .meta files whose asset is gone

DotNet~/EgoMDM.Package.Tests applies the same rules and fails on a missing, orphaned, duplicated or malformed
.meta; keep the two in step.
"""
import argparse
import os
import subprocess
import sys
import uuid

PACKAGE_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SAMPLES = "Samples~"
SKIPPED_DIR_NAMES = {"bin", "obj"}

FOLDER_META = """fileFormatVersion: 2
guid: {guid}
folderAsset: yes
DefaultImporter:
  externalObjects: {{}}
  userData: 
  assetBundleName: 
  assetBundleVariant: 
"""

SCRIPT_META = """fileFormatVersion: 2
guid: {guid}
MonoImporter:
  externalObjects: {{}}
  serializedVersion: 2
  defaultReferences: []
  executionOrder: 0
  icon: {{instanceID: 0}}
  userData: 
  assetBundleName: 
  assetBundleVariant: 
"""

# No importer section: Unity picks the importer from the extension (asmdef, json, onnx, text) and fills it in.
MINIMAL_META = """fileFormatVersion: 2
guid: {guid}
"""


def is_unity_visible(rel_path):
    """True when Unity imports this package-relative path (forward slashes), by the rules above."""
    parts = rel_path.split("/")
    for i, name in enumerate(parts):
        if name.startswith("."):
            return False
        if name in SKIPPED_DIR_NAMES and i < len(parts) - 1:
            return False
        if name.endswith("~"):
            # Only the samples' contents count, never the Samples~ folder itself.
            if not (i == 0 and name == SAMPLES and len(parts) > 1):
                return False
    return True


def candidate_files(root, tracked_only):
    """Files git would commit (tracked plus untracked-but-not-ignored), or every file when git is absent."""
    args = ["git", "-C", root, "ls-files", "-z", "--cached"]
    if not tracked_only:
        args += ["--others", "--exclude-standard"]
    try:
        out = subprocess.run(args, check=True, capture_output=True).stdout
        files = sorted({p for p in out.decode("utf-8").split("\0") if p})
        return [p for p in files if os.path.isfile(os.path.join(root, p))]
    except (OSError, subprocess.CalledProcessError):
        found = []
        for dirpath, dirnames, filenames in os.walk(root):
            dirnames[:] = [d for d in dirnames if not d.startswith(".") and d not in SKIPPED_DIR_NAMES]
            for f in filenames:
                found.append(os.path.relpath(os.path.join(dirpath, f), root).replace(os.sep, "/"))
        return sorted(found)


def assets_and_metas(root, tracked_only=False):
    """(assets, metas): Unity-visible asset paths (files and their folders) and the .meta files present."""
    assets, metas = {}, set()
    for rel in candidate_files(root, tracked_only):
        if not is_unity_visible(rel):
            continue
        if rel.endswith(".meta"):
            metas.add(rel)
            continue
        assets[rel] = "file"
        parts = rel.split("/")
        for i in range(1, len(parts)):
            folder = "/".join(parts[:i])
            if is_unity_visible(folder):
                assets[folder] = "folder"
    return assets, metas


def meta_text(rel, kind):
    guid = uuid.uuid4().hex
    if kind == "folder":
        return FOLDER_META.format(guid=guid)
    if rel.endswith(".cs"):
        return SCRIPT_META.format(guid=guid)
    return MINIMAL_META.format(guid=guid)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--check", action="store_true", help="report only; exit 1 on a missing or orphaned .meta")
    parser.add_argument("--tracked-only", action="store_true", help="only files git already tracks")
    parser.add_argument("--prune", action="store_true", help="delete orphaned .meta files")
    parser.add_argument("--root", default=PACKAGE_ROOT, help="package root (default: this script's package)")
    args = parser.parse_args(argv)

    assets, metas = assets_and_metas(args.root, args.tracked_only)
    missing = sorted(a for a in assets if a + ".meta" not in metas
                     and not os.path.exists(os.path.join(args.root, a + ".meta")))
    orphaned = sorted(m for m in metas if m[:-len(".meta")] not in assets
                      and not os.path.exists(os.path.join(args.root, m[:-len(".meta")])))

    if args.prune and not args.check:
        for m in orphaned:
            os.remove(os.path.join(args.root, m))
            print(f"deleted orphan: {m}")
        orphaned = []
    for m in orphaned:
        print(f"orphaned: {m} (its asset is gone: delete it, run with --prune, or restore the asset)")
    if args.check:
        for a in missing:
            print(f"missing: {a}.meta")
        return 1 if missing or orphaned else 0

    for a in missing:
        path = os.path.join(args.root, a + ".meta")
        with open(path, "x", encoding="utf-8", newline="\n") as f:
            f.write(meta_text(a, assets[a]))
        print(f"created: {a}.meta")
    print(f"{len(missing)} created, {len(orphaned)} orphaned, {len(assets)} assets")
    return 1 if orphaned else 0


if __name__ == "__main__":
    sys.exit(main())
