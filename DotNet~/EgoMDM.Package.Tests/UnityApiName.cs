using System;
using System.Reflection;
using System.Text;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// Writes a type or member the way unity6-api.db's <c>fqn</c> column does (XML-doc style, as found in the file):
    /// <c>Ns.Type.Member(ParamType,ParamType&amp;)</c>, no parentheses for a parameterless method, <c>#ctor</c> for
    /// constructors, <c>Ns.Generic`1</c> for a generic type but <c>Ns.Generic_1.Member</c> for its members,
    /// <c>Ns.List`1&lt;Arg&gt;</c> for a constructed generic parameter type, and a generic parameter by its name.
    /// </summary>
    public static class UnityApiName
    {
        public static string Kind(MemberInfo member)
        {
            switch (member)
            {
                case Type _: return "type";
                case FieldInfo _: return "field";
                case PropertyInfo _: return "property";
                case EventInfo _: return "event";
                default: return "method";
            }
        }

        public static string OfType(Type type) => TypePath(type);

        /// <summary>The member's fqn with the member prefix the database uses for generic types ('`' as '_').</summary>
        public static string OfMember(MemberInfo member)
        {
            if (member is Type t) return OfType(t);
            string owner = TypePath(member.DeclaringType).Replace('`', '_');
            switch (member)
            {
                case ConstructorInfo c: return owner + ".#ctor" + Parameters(c.GetParameters());
                case MethodInfo m: return owner + "." + m.Name + Parameters(m.GetParameters());
                case PropertyInfo p:
                    var index = p.GetIndexParameters();
                    return owner + "." + p.Name + (index.Length > 0 ? Parameters(index) : "");
                default: return owner + "." + member.Name;
            }
        }

        static string TypePath(Type type)
        {
            if (type.IsNested) return TypePath(type.DeclaringType) + "." + type.Name;
            return string.IsNullOrEmpty(type.Namespace) ? type.Name : type.Namespace + "." + type.Name;
        }

        static string Parameters(ParameterInfo[] parameters)
        {
            if (parameters.Length == 0) return "";
            var sb = new StringBuilder("(");
            for (int i = 0; i < parameters.Length; i++)
            {
                if (i > 0) sb.Append(',');
                sb.Append(ParameterType(parameters[i].ParameterType));
            }
            return sb.Append(')').ToString();
        }

        static string ParameterType(Type type)
        {
            if (type.IsByRef) return ParameterType(type.GetElementType()) + "&";
            if (type.IsPointer) return ParameterType(type.GetElementType()) + "*";
            if (type.IsArray) return ParameterType(type.GetElementType()) + "[" + new string(',', type.GetArrayRank() - 1) + "]";
            if (type.IsGenericParameter) return type.Name;
            if (type.IsGenericType)
            {
                var sb = new StringBuilder(TypePath(type.GetGenericTypeDefinition())).Append('<');
                var args = type.GetGenericArguments();
                for (int i = 0; i < args.Length; i++)
                {
                    if (i > 0) sb.Append(',');
                    sb.Append(ParameterType(args[i]));
                }
                return sb.Append('>').ToString();
            }
            return TypePath(type);
        }
    }
}
