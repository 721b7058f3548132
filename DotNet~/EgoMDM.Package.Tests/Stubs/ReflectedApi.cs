using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Text;

namespace EgoMDM.Package.Tests
{
    /// <summary>A stub type and its public/protected declared members, in ApiSignature's canonical form.</summary>
    public static class ReflectedApi
    {
        const BindingFlags Declared = BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.Instance |
                                      BindingFlags.Static | BindingFlags.DeclaredOnly;

        public static string TypeFqn(Type t)
        {
            if (t.IsNested) return TypeFqn(t.DeclaringType) + "." + t.Name;
            return string.IsNullOrEmpty(t.Namespace) ? t.Name : t.Namespace + "." + t.Name;
        }

        public static string Kind(Type t) =>
            t.IsEnum ? "enum" : t.IsValueType ? "struct" : t.IsInterface ? "interface" :
            typeof(Delegate).IsAssignableFrom(t) && t != typeof(Delegate) && t != typeof(MulticastDelegate) ? "delegate" : "class";

        public static string Name(Type t)
        {
            if (t.IsByRef) return Name(t.GetElementType());
            if (t.IsPointer) return Name(t.GetElementType()) + "*";
            if (t.IsArray) return Name(t.GetElementType()) + "[" + new string(',', t.GetArrayRank() - 1) + "]";
            if (t.IsGenericParameter) return (t.DeclaringMethod != null ? "!!" : "!") + t.GenericParameterPosition;
            if (t.IsGenericType && !t.IsGenericTypeDefinition)
            {
                var args = t.GetGenericArguments();
                return TypeFqn(t.GetGenericTypeDefinition()) + "<" + string.Join(",", args.Select(Name)) + ">";
            }
            if (t.IsGenericTypeDefinition)
            {
                // An open generic used as a type (inside its own declaration): its parameters are !0, !1 ...
                var args = t.GetGenericArguments();
                return TypeFqn(t) + "<" + string.Join(",", args.Select(Name)) + ">";
            }
            return TypeFqn(t);
        }

        static bool Visible(MethodBase m) => m != null && (m.IsPublic || m.IsFamily || m.IsFamilyOrAssembly);

        static List<ApiParameter> Parameters(ParameterInfo[] ps, bool extension)
        {
            var list = new List<ApiParameter>();
            for (int i = 0; i < ps.Length; i++)
            {
                var p = ps[i];
                string mod = "";
                if (p.ParameterType.IsByRef)
                    mod = p.IsOut ? "out" : (p.IsIn || p.IsDefined(typeof(IsReadOnlyAttribute), false)) ? "in" : "ref";
                else if (p.IsDefined(typeof(ParamArrayAttribute), false)) mod = "params";
                else if (extension && i == 0) mod = "this";
                list.Add(new ApiParameter { Modifier = mod, Type = Name(p.ParameterType), Optional = p.IsOptional || p.HasDefaultValue });
            }
            return list;
        }

        static string Returns(Type t, ParameterInfo rp)
        {
            if (!t.IsByRef) return Name(t);
            bool ro = rp != null && rp.IsDefined(typeof(IsReadOnlyAttribute), false);
            return (ro ? "ref readonly " : "ref ") + Name(t.GetElementType());
        }

        public static ApiType Of(Type t)
        {
            var api = new ApiType
            {
                Fqn = TypeFqn(t), Kind = Kind(t), Static = t.IsAbstract && t.IsSealed && t.IsClass,
                Assembly = t.Assembly.GetName().Name,
            };
            foreach (MemberInfo m in t.GetMembers(Declared))
            {
                if (m.IsDefined(typeof(CompilerGeneratedAttribute), false)) continue;
                string owner = api.Fqn;
                switch (m)
                {
                    case FieldInfo f when !f.IsSpecialName && (f.IsPublic || f.IsFamily || f.IsFamilyOrAssembly):
                        api.Add(new ApiMember
                        {
                            Owner = owner, Name = f.Name, Kind = "field", Static = f.IsStatic, Returns = Name(f.FieldType),
                            FieldModifier = f.IsLiteral ? "const" : f.IsInitOnly ? "readonly" : "",
                        });
                        break;
                    case ConstructorInfo c when Visible(c) && !c.IsStatic:
                        // A struct's parameterless constructor is not declared in C# 9; reflection does not list it.
                        api.Add(new ApiMember { Owner = owner, Name = ".ctor", Kind = "constructor", Parameters = Parameters(c.GetParameters(), false), Returns = "" });
                        break;
                    case MethodInfo mi when Visible(mi) && (!mi.IsSpecialName || mi.Name.StartsWith("op_", StringComparison.Ordinal)):
                        if (t.IsInterface == false && mi.Name.Contains('.')) break; // explicit interface implementation
                        api.Add(new ApiMember
                        {
                            Owner = owner, Name = mi.Name, Kind = "method", Static = mi.IsStatic,
                            Arity = mi.IsGenericMethodDefinition ? mi.GetGenericArguments().Length : 0,
                            Parameters = Parameters(mi.GetParameters(), mi.IsDefined(typeof(ExtensionAttribute), false)),
                            Returns = Returns(mi.ReturnType, mi.ReturnParameter),
                        });
                        break;
                    case PropertyInfo p:
                        var get = p.GetMethod; var set = p.SetMethod;
                        if (!Visible(get) && !Visible(set)) break;
                        var acc = new List<string>();
                        if (Visible(get)) acc.Add("get");
                        if (Visible(set)) acc.Add("set");
                        var any = Visible(get) ? get : set;
                        api.Add(new ApiMember
                        {
                            Owner = owner, Name = p.Name, Kind = "property", Static = any.IsStatic,
                            Parameters = Parameters(p.GetIndexParameters(), false), Returns = Returns(p.PropertyType, get?.ReturnParameter),
                            Accessors = string.Join(";", acc),
                        });
                        break;
                    case EventInfo e when Visible(e.AddMethod):
                        api.Add(new ApiMember { Owner = owner, Name = e.Name, Kind = "event", Static = e.AddMethod.IsStatic, Returns = Name(e.EventHandlerType) });
                        break;
                }
            }
            return api;
        }

        public static bool IsVisible(Type t) => t.IsPublic || (t.IsNestedPublic && IsVisible(t.DeclaringType)) ||
                                                 (t.IsNestedFamily && IsVisible(t.DeclaringType));
    }
}
