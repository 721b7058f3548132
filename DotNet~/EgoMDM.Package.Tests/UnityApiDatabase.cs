using System;
using System.Collections.Generic;
using System.IO;
using Microsoft.Data.Sqlite;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// Unity 6's public scripting API (shared/unity-api/unity6-api.db, table api_records) as fqn -> member kind.
    /// Loaded once: 42k short rows.
    /// </summary>
    public sealed class UnityApiDatabase
    {
        readonly Dictionary<string, string> _kinds = new Dictionary<string, string>(StringComparer.Ordinal);

        public static string DefaultPath => Path.Combine(PackageRoot.Shared, "unity-api", "unity6-api.db");

        static UnityApiDatabase _shared;

        public static UnityApiDatabase Shared => _shared ?? (_shared = Load(DefaultPath));

        public int Count => _kinds.Count;

        public static UnityApiDatabase Load(string path)
        {
            if (!File.Exists(path))
                throw new FileNotFoundException("Unity API database not found: shared/ must sit beside the package root (or set EGOMDM_SHARED to its folder)", path);
            var db = new UnityApiDatabase();
            var csb = new SqliteConnectionStringBuilder { DataSource = path, Mode = SqliteOpenMode.ReadOnly };
            using (var connection = new SqliteConnection(csb.ToString()))
            {
                connection.Open();
                using (var command = connection.CreateCommand())
                {
                    command.CommandText = "SELECT fqn, member_type FROM api_records";
                    using (var reader = command.ExecuteReader())
                        while (reader.Read())
                            db._kinds[reader.GetString(0)] = reader.IsDBNull(1) ? "" : reader.GetString(1);
                }
            }
            return db;
        }

        public bool TryGetKind(string fqn, out string kind) => _kinds.TryGetValue(fqn, out kind);

        HashSet<string> _owners;

        /// <summary>
        /// Whether the database documents the type: as a type row, or through its members alone (some types have
        /// member pages but no type page, e.g. Unity.Jobs.IJob has only Unity.Jobs.IJob.Execute). Member fqns name
        /// a generic owner with '_' (NativeArray_1), type rows with '`'.
        /// </summary>
        public bool HasType(string typeFqn)
        {
            if (_kinds.TryGetValue(typeFqn, out string k) && k == "type") return true;
            if (_owners == null)
            {
                var owners = new HashSet<string>(StringComparer.Ordinal);
                foreach (var kv in _kinds)
                {
                    if (kv.Value == "type") continue;
                    string name = kv.Key;
                    int paren = name.IndexOf('(');
                    if (paren >= 0) name = name.Substring(0, paren);
                    int dot = name.LastIndexOf('.');
                    if (dot > 0) owners.Add(name.Substring(0, dot));
                }
                _owners = owners;
            }
            return _owners.Contains(typeFqn.Replace('`', '_'));
        }

        /// <summary>The fqn of every type the database documents.</summary>
        public IEnumerable<string> TypeNames
        {
            get
            {
                foreach (var kv in _kinds)
                    if (kv.Value == "type") yield return kv.Key;
            }
        }
    }
}
