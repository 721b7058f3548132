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
